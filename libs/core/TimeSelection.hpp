#pragma once
// The `-time`, `-latestTime` and `-noZero` options of post-processing tools, as OpenFOAM's
// timeSelector: `-time '0.1,0.2:0.5'` is a comma-separated list of single times and
// inclusive ranges (`:0.5` and `0.2:` leave one end open). A single time selects the
// folder with that value (to OpenFOAM's matching tolerance); naming a time that does not
// exist is an error that lists the available times.

#include "core/Case.hpp"

#include <string>
#include <vector>

namespace mps {

struct TimeSelectionOptions {
    std::string time;          // the `-time` argument, empty for all
    bool latestTime = false;
    bool noZero = false;       // leave out the 0 folder (when not selected explicitly)
};

std::vector<TimeDirectory> selectTimes(const std::vector<TimeDirectory>& available,
                                       const TimeSelectionOptions& options);

// The case's time folders chosen by `options`, as the post-processing tools take them: a
// case without time folders, or a selection that leaves none, is an error naming the case.
std::vector<TimeDirectory> selectCaseTimes(const Case& simulationCase, const TimeSelectionOptions& options);

} // namespace mps
