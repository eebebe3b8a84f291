#include "numerics/bodies/PrescribedMotion.hpp"

#include "core/Selector.hpp"
#include "numerics/bodies/SinusoidalMotion.hpp"
#include "numerics/bodies/TabulatedMotion.hpp"

namespace mps::numerics {

std::unique_ptr<PrescribedMotion> PrescribedMotion::New(const Dictionary& dict, const Case& simulationCase,
                                                        int dimension)
{
    enum class Kind { sinusoidal, table };
    static const Selector<Kind> kinds("motion", {{"sinusoidal", Kind::sinusoidal}, {"table", Kind::table}});
    if (kinds.select(dict, "motion") == Kind::sinusoidal) {
        return std::make_unique<SinusoidalMotion>(dict, dimension);
    }
    return std::make_unique<TabulatedMotion>(dict, simulationCase, dimension);
}

Vector rotationAxis(const Dictionary& dict, int dimension)
{
    const Vector axis = dict.getOrDefault<Vector>("axis", Vector::UnitZ());
    if (!(axis.norm() > 0)) {
        throw dict.error("axis", "the rotation axis must not be the zero vector");
    }
    if (dimension == 2 && (axis.x() != 0 || axis.y() != 0)) {
        throw dict.error("axis", "a 2D body rotates in the x-y plane: the axis must be (0 0 1)");
    }
    return axis.normalized();
}

} // namespace mps::numerics
