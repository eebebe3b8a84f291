#include "numerics/walls/WallTreatment.hpp"

#include "numerics/walls/DummyParticleWalls.hpp"
#include "numerics/walls/NeumannWalls.hpp"

#include <algorithm>

namespace mps::numerics {

const Selector<WallTreatment::Constructor::Function>& WallTreatment::types()
{
    static const Selector<Constructor::Function> table("wall boundary", {
        {"neumann", Constructor::of<NeumannWall>},
        {"neumannLayers", Constructor::of<NeumannLayers>},
        {"dummyParticles", Constructor::of<DummyParticleWalls>},
    });
    return table;
}

void WallTreatment::updateMasks(std::span<const label> types)
{
    const std::size_t count = types.size();
    for (auto* mask : {&fluid_, &interacting_, &numberDensity_, &surfaceCandidates_, &cover_, &divergenceNeighbours_, &solvers_}) {
        mask->resize(count);
    }
    for (std::size_t i = 0; i < count; ++i) {
        const auto t = static_cast<std::size_t>(types[i]);
        fluid_[i] = types[i] == static_cast<label>(ParticleType::fluid);
        interacting_[i] = rules_.interacts[t];
        numberDensity_[i] = rules_.countsInNumberDensity[t];
        surfaceCandidates_[i] = rules_.mayBeOnSurface[t];
        cover_[i] = rules_.covers[t];
        divergenceNeighbours_[i] = rules_.interacts[t] && !rules_.takesPartnerPressure[t];
        solvers_[i] = rules_.solvesPressure[t];
    }
}

bool WallTreatment::symmetricMatrix() const
{
    return std::none_of(rules_.takesPartnerPressure.begin(), rules_.takesPartnerPressure.end(),
                        [](bool takes) { return takes; });
}

} // namespace mps::numerics
