#include "numerics/pressure/BoomerAMGSettings.hpp"

#include "core/Selector.hpp"

#include <sstream>

namespace mps::numerics {

namespace {

const Selector<int>& coarsenings()
{
    static const Selector<int> table("BoomerAMG coarsening", {
        {"Falgout", 6},
        {"PMIS", 8},
        {"HMIS", 10},
    });
    return table;
}

const Selector<int>& smoothers()
{
    static const Selector<int> table("BoomerAMG smoother", {
        {"GaussSeidel", 6},
        {"l1GaussSeidel", 8},
        {"Chebyshev", 16},
        {"l1Jacobi", 18},
    });
    return table;
}

} // namespace

BoomerAMGSettings BoomerAMGSettings::read(const Dictionary& dict)
{
    BoomerAMGSettings s;
    s.coarsening = coarsenings().select(dict, "coarsening", "PMIS");
    s.strongThreshold = dict.getOrDefault<scalar>("strongThreshold", s.strongThreshold);
    if (!(s.strongThreshold > 0 && s.strongThreshold < 1)) {
        std::ostringstream message;
        message << "strongThreshold must lie between 0 and 1, not " << s.strongThreshold;
        throw dict.error("strongThreshold", message.str());
    }
    s.aggressiveLevels = dict.getOrDefault<int>("aggressiveLevels", s.aggressiveLevels);
    if (s.aggressiveLevels < 0) {
        throw dict.error("aggressiveLevels", "aggressiveLevels must be 0 or more");
    }
    s.interpolationElements = dict.getOrDefault<int>("interpolationElements", s.interpolationElements);
    if (s.interpolationElements < 1) {
        throw dict.error("interpolationElements", "interpolationElements must be at least 1");
    }
    s.smoother = smoothers().select(dict, "smoother", "l1GaussSeidel");
    s.smootherSweeps = dict.getOrDefault<int>("smootherSweeps", s.smootherSweeps);
    if (s.smootherSweeps < 1) {
        throw dict.error("smootherSweeps", "smootherSweeps must be at least 1");
    }
    return s;
}

} // namespace mps::numerics
