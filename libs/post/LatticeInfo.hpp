#pragma once
// Description
//     What the samplers need to know of the particle lattice, read from constant/lattice
//     (written by mpsGenerate): the dimension, the initial spacing l0 and the bounding box
//     of the generated particles. Probe radii and connectivity distances are given in l0,
//     and probe locations are checked against the box.
//
// Usage (constant/lattice)
//     dimension   2;
//     l0          0.005;
//     boundsMin   (0 0 0);
//     boundsMax   (1.61 0.6 0);

#include "core/Case.hpp"
#include "core/Types.hpp"

namespace mps {

struct LatticeInfo {
    int dimension = 2;
    scalar l0 = 0;
    Vector boundsMin = Vector::Zero();
    Vector boundsMax = Vector::Zero();

    static LatticeInfo read(const Case& simulationCase);
    static LatticeInfo fromDictionary(const Dictionary& dict);

    // Whether `point` lies in the box enlarged by `tolerance` on every side (in 2D z is
    // not checked: every particle has z = 0 and so has every meaningful point).
    bool contains(const Vector& point, scalar tolerance) const;
};

} // namespace mps
