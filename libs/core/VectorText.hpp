#pragma once
// Description
//     A vector as messages and logs write it: "(x y z)", in the stream's default format.

#include "core/Types.hpp"

#include <string>

namespace mps {

std::string vectorText(const Vector& v);

} // namespace mps
