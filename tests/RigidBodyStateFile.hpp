#pragma once
// The rows of a rigidBodyState function object's file (postProcessing/<name>/<start>/<body>.dat),
// for the solver and stability tests: time, centre, rotation (degrees), U, omega, force,
// moment, 19 numbers a row.

#include "core/Types.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mps::test {

inline std::vector<std::vector<scalar>> rigidBodyStateRows(const std::filesystem::path& file)
{
    std::ifstream in(file);
    REQUIRE(in);
    std::vector<std::vector<scalar>> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') {
            continue;
        }
        std::istringstream words(line);
        std::vector<scalar> row;
        scalar value;
        while (words >> value) {
            row.push_back(value);
        }
        REQUIRE(row.size() == 19);
        rows.push_back(row);
    }
    return rows;
}

} // namespace mps::test
