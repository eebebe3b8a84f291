#pragma once
// Description
//     A rigid motion replayed from a table: rows "t X..." in a file relative to the
//     case's constant/, '#' starting a comment. The displacement is one number along
//     `direction` ((1 0 0) when absent) or two or three components; with `axis` the last
//     number of a row is the angle in degrees about that axis through `origin`. Every row
//     has the same count. Velocity and acceleration are the derivatives of a natural cubic
//     spline through each column (CubicSpline.hpp); before the first row and after the last
//     the body stays at the end row's pose, at rest, so a table should start and end at rest.
//
// Usage
//     motion      table;
//     file        "pistonMotion.dat";  // rows "t X" (X along direction)
//     direction   (1 0 0);
//     // or rows "t Xx Xy [Xz] angle" with
//     axis        (0 0 1);
//     origin      (0.5 0.2 0);

#include "numerics/bodies/CubicSpline.hpp"
#include "numerics/bodies/PrescribedMotion.hpp"

#include <filesystem>
#include <vector>

namespace mps::numerics {

class TabulatedMotion final : public PrescribedMotion {
public:
    TabulatedMotion(const Dictionary& dict, const Case& simulationCase, int dimension);

    RigidMotionState at(scalar time) const override;
    bool rotates() const override { return rotates_; }

private:
    // The rows of the file, each of the same length; errors name the file and line.
    static std::vector<std::vector<scalar>> readRows(const std::filesystem::path& file);

    bool rotates_ = false;
    Vector direction_ = Vector::UnitX();  // for one displacement column
    Vector axis_ = Vector::UnitZ();
    Vector origin_ = Vector::Zero();
    std::vector<CubicSpline> displacement_;  // one per column: 1, 2 or 3
    CubicSpline angle_;                      // rad
};

} // namespace mps::numerics
