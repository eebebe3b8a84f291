#include "core/Error.hpp"

namespace mps {

std::string SourcePosition::str() const
{
    if (file.empty()) {
        return {};
    }
    return line > 0 ? file + ":" + std::to_string(line) : file;
}

namespace {

std::string withPosition(const std::string& message, const SourcePosition& where)
{
    const std::string position = where.str();
    return position.empty() ? message : position + ": " + message;
}

} // namespace

Error::Error(const std::string& message, SourcePosition where)
    : std::runtime_error(withPosition(message, where)), message_(message), where_(std::move(where))
{
}

} // namespace mps
