#pragma once
// Description
//     Turns a broken expectation into a libFuzzer crash: the finding is printed and the
//     process aborts, so libFuzzer saves the input as a crash artifact.

#include "ReaderChecks.hpp"

#include <cstdio>
#include <cstdlib>

namespace mps::fuzz {

template <class Check> void runOrAbort(Check&& check)
{
    try {
        check();
    } catch (const ReaderFinding& finding) {
        std::fprintf(stderr, "==mps-fuzz== FINDING: %s\n", finding.what());
        std::abort();
    }
}

} // namespace mps::fuzz
