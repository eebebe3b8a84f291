#pragma once
// Description
//     The natural cubic spline through (t_k, y_k) on increasing, possibly uneven t_k: the
//     interpolant with continuous first and second derivatives and zero second derivative
//     at both ends. A motion replayed from a table (TabulatedMotion.hpp) takes its
//     velocity and acceleration from it, so a wall's acceleration is continuous where the
//     table's displacement is smooth. Outside [t_0, t_last] the value is held at the end
//     row's and the derivatives are zero.

#include "core/Types.hpp"

#include <vector>

namespace mps::numerics {

class CubicSpline {
public:
    CubicSpline() = default;
    // At least two points; times must increase (the caller checks and reports where).
    CubicSpline(std::vector<scalar> times, std::vector<scalar> values);

    scalar value(scalar t) const;
    scalar derivative(scalar t) const;
    scalar secondDerivative(scalar t) const;

private:
    // The interval [t_k, t_k+1] holding t, or -1 outside the table.
    long interval(scalar t) const;

    std::vector<scalar> t_, y_, m_;  // m_: second derivatives at the knots
};

} // namespace mps::numerics
