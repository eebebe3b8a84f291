#include "numerics/bodies/TabulatedMotion.hpp"

#include <Eigen/Geometry>
#include <fstream>
#include <numbers>
#include <sstream>

namespace mps::numerics {

std::vector<std::vector<scalar>> TabulatedMotion::readRows(const std::filesystem::path& file)
{
    std::ifstream in(file);
    if (!in) {
        throw Error("cannot open the motion table " + file.string(), {file.string(), 0});
    }
    std::vector<std::vector<scalar>> rows;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        std::istringstream words(line.substr(0, line.find('#')));
        std::vector<scalar> values;
        scalar value;
        while (words >> value) {
            values.push_back(value);
        }
        if (!words.eof()) {
            throw Error("expected numbers (t X...) in the motion table", {file.string(), lineNumber});
        }
        if (values.empty()) {
            continue;
        }
        if (!rows.empty() && values.size() != rows.front().size()) {
            throw Error("expected " + std::to_string(rows.front().size()) + " numbers as in the first row, found " +
                            std::to_string(values.size()),
                        {file.string(), lineNumber});
        }
        if (!rows.empty() && !(values[0] > rows.back()[0])) {
            throw Error("times in the motion table must increase", {file.string(), lineNumber});
        }
        rows.push_back(std::move(values));
    }
    if (rows.size() < 3) {
        throw Error("a motion table needs at least three rows", {file.string(), 0});
    }
    return rows;
}

TabulatedMotion::TabulatedMotion(const Dictionary& dict, const Case& simulationCase, int dimension)
{
    dict.checkKeywords({"motion", "file", "direction", "axis", "origin"});
    rotates_ = dict.found("axis");
    axis_ = rotationAxis(dict, dimension);
    origin_ = dict.getOrDefault<Vector>("origin", Vector::Zero());
    direction_ = dict.getOrDefault<Vector>("direction", Vector::UnitX());
    if (!(direction_.norm() > 0)) {
        throw dict.error("direction", "direction must not be the zero vector");
    }
    direction_.normalize();

    const std::filesystem::path file = simulationCase.constant() / dict.get<std::string>("file");
    const auto rows = readRows(file);
    const std::size_t columns = rows.front().size() - 1 - (rotates_ ? 1 : 0);
    const std::size_t mostColumns = static_cast<std::size_t>(dimension);
    if ((columns == 0 && !rotates_) || columns > mostColumns) {
        throw Error(std::string("expected rows 't X', 't Xx Xy") + (dimension == 3 ? " [Xz]" : "") + "'" +
                        (rotates_ ? " followed by the angle (the dictionary gives an axis)" : "") + ", found " +
                        std::to_string(rows.front().size()) + " numbers",
                    {file.string(), 0});
    }
    std::vector<scalar> times;
    for (const auto& row : rows) {
        times.push_back(row[0]);
    }
    auto column = [&](std::size_t c, scalar scale) {
        std::vector<scalar> values;
        for (const auto& row : rows) {
            values.push_back(scale * row[c]);
        }
        return CubicSpline(times, std::move(values));
    };
    for (std::size_t c = 1; c <= columns; ++c) {
        displacement_.push_back(column(c, 1));
    }
    if (rotates_) {
        angle_ = column(columns + 1, std::numbers::pi / 180);
    }
}

RigidMotionState TabulatedMotion::at(scalar time) const
{
    RigidMotionState state;
    state.origin = origin_;
    if (displacement_.size() == 1) {
        state.displacement = displacement_[0].value(time) * direction_;
        state.velocity = displacement_[0].derivative(time) * direction_;
        state.acceleration = displacement_[0].secondDerivative(time) * direction_;
    } else {
        for (std::size_t c = 0; c < displacement_.size(); ++c) {
            const auto d = static_cast<Eigen::Index>(c);
            state.displacement[d] = displacement_[c].value(time);
            state.velocity[d] = displacement_[c].derivative(time);
            state.acceleration[d] = displacement_[c].secondDerivative(time);
        }
    }
    if (rotates_) {
        state.rotation = Eigen::AngleAxisd(angle_.value(time), axis_).toRotationMatrix();
        state.angularVelocity = angle_.derivative(time) * axis_;
        state.angularAcceleration = angle_.secondDerivative(time) * axis_;
    }
    return state;
}

} // namespace mps::numerics
