#include "numerics/bodies/CubicSpline.hpp"

#include <algorithm>

namespace mps::numerics {

CubicSpline::CubicSpline(std::vector<scalar> times, std::vector<scalar> values)
    : t_(std::move(times)), y_(std::move(values)), m_(t_.size(), 0)
{
    // Continuity of the first derivative at the interior knots gives a tridiagonal system
    // for the second derivatives (m = 0 at both ends), solved by the Thomas algorithm.
    const std::size_t n = t_.size();
    if (n < 3) {
        return;
    }
    std::vector<scalar> diagonal(n, 1), upper(n, 0), right(n, 0);
    for (std::size_t k = 1; k + 1 < n; ++k) {
        const scalar hMinus = t_[k] - t_[k - 1];
        const scalar hPlus = t_[k + 1] - t_[k];
        const scalar lower = hMinus / 6;
        diagonal[k] = (hMinus + hPlus) / 3;
        upper[k] = hPlus / 6;
        right[k] = (y_[k + 1] - y_[k]) / hPlus - (y_[k] - y_[k - 1]) / hMinus;
        const scalar factor = lower / diagonal[k - 1];
        diagonal[k] -= factor * upper[k - 1];
        right[k] -= factor * right[k - 1];
    }
    for (std::size_t k = n - 2; k >= 1; --k) {
        m_[k] = (right[k] - upper[k] * m_[k + 1]) / diagonal[k];
    }
}

long CubicSpline::interval(scalar t) const
{
    if (t_.size() < 2 || t < t_.front() || t > t_.back()) {
        return -1;
    }
    const auto upper = std::upper_bound(t_.begin(), t_.end(), t);
    const long k = static_cast<long>(upper - t_.begin()) - 1;
    return std::min(k, static_cast<long>(t_.size()) - 2);
}

scalar CubicSpline::value(scalar t) const
{
    const long k = interval(t);
    if (k < 0) {
        return t < t_.front() ? y_.front() : y_.back();
    }
    const scalar h = t_[k + 1] - t_[k];
    const scalar a = (t_[k + 1] - t) / h;
    const scalar b = (t - t_[k]) / h;
    return a * y_[k] + b * y_[k + 1] + ((a * a * a - a) * m_[k] + (b * b * b - b) * m_[k + 1]) * h * h / 6;
}

scalar CubicSpline::derivative(scalar t) const
{
    const long k = interval(t);
    if (k < 0) {
        return 0;
    }
    const scalar h = t_[k + 1] - t_[k];
    const scalar a = (t_[k + 1] - t) / h;
    const scalar b = (t - t_[k]) / h;
    return (y_[k + 1] - y_[k]) / h + ((1 - 3 * a * a) * m_[k] + (3 * b * b - 1) * m_[k + 1]) * h / 6;
}

scalar CubicSpline::secondDerivative(scalar t) const
{
    const long k = interval(t);
    if (k < 0) {
        return 0;
    }
    const scalar h = t_[k + 1] - t_[k];
    return ((t_[k + 1] - t) * m_[k] + (t - t_[k]) * m_[k + 1]) / h;
}

} // namespace mps::numerics
