#include "core/Application.hpp"

#include <iostream>

namespace mps {

// Kept equal to project(VERSION) in the top-level CMakeLists.txt.
const char* version()
{
    return "0.1.0";
}

void logInfo(const std::string& line)
{
    std::cout << line << '\n';
}

void logWarning(const std::string& line, const SourcePosition& where)
{
    const std::string position = where.str();
    std::cout << "--> WARNING: " << (position.empty() ? "" : position + ": ") << line << std::endl;
}

} // namespace mps
