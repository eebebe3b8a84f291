#pragma once
// Description
//     The settings of hypre's BoomerAMG preconditioner (pressure/BoomerAMG.hpp), read from
//     the `pressure` dictionary of system/mpsSolution beside the solver's own keywords.
//
// Usage (system/mpsSolution, with the PCG solver)
//     preconditioner  BoomerAMG;
//     coarsening      PMIS;           // PMIS | HMIS | Falgout
//     strongThreshold 0.5;            // hypre's theta: a coupling is strong above it
//     aggressiveLevels 1;             // levels coarsened aggressively (cheaper set-up)
//     interpolationElements 2;        // at most this many interpolation weights a row
//     smoother        l1GaussSeidel;  // l1GaussSeidel | GaussSeidel | l1Jacobi | Chebyshev
//     smootherSweeps  1;

#include "core/Dictionary.hpp"
#include "core/Types.hpp"

namespace mps::numerics {

struct BoomerAMGSettings {
    int coarsening = 8;     // hypre's CoarsenType: 8 PMIS
    scalar strongThreshold = 0.5;
    int aggressiveLevels = 1;
    int interpolationElements = 2;
    int smoother = 8;       // hypre's RelaxType: 8 l1-scaled hybrid symmetric Gauss-Seidel
    int smootherSweeps = 1;

    // Reads and checks the keywords above from the `pressure` dictionary.
    static BoomerAMGSettings read(const Dictionary& pressure);
};

// The keywords BoomerAMGSettings::read takes.
inline constexpr const char* boomerAMGKeywords[] = {"coarsening", "strongThreshold", "aggressiveLevels",
                                                    "interpolationElements", "smoother", "smootherSweeps"};

} // namespace mps::numerics
