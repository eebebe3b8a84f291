#pragma once
// Basic numeric types shared by every library, named as OpenFOAM names them.

#include <Eigen/Core>
#include <cstdint>

namespace mps {

using scalar = double;
using label = std::int64_t;

// Vectors always have three components, also in 2D (z = 0), as OpenFOAM stores them:
// files, VTK arrays and glyphs stay the same whatever the dimension.
using Vector = Eigen::Vector3d;

} // namespace mps
