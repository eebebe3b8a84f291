#include "core/VectorText.hpp"

#include <sstream>

namespace mps {

std::string vectorText(const Vector& v)
{
    std::ostringstream s;
    s << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ')';
    return s.str();
}

} // namespace mps
