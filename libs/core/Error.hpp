#pragma once
// The one exception type for user-facing errors: bad input, missing files, numerical failure.
// It carries where the problem is (file and line) so every tool reports it the same way.

#include <stdexcept>
#include <string>

namespace mps {

// A place in an input file; line 0 means "the file as a whole" (or no file, if file is empty).
struct SourcePosition {
    std::string file;
    int line = 0;

    // "system/controlDict:12", "system/controlDict" or "" when unknown.
    std::string str() const;
};

// what() is "<file>:<line>: <message>", "<file>: <message>" or just the message, as much
// of the position as is known; message() and where() give the parts (Application prints
// them as `--> FATAL ERROR`).
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message, SourcePosition where = {});

    // The message without the position.
    const std::string& message() const { return message_; }
    const SourcePosition& where() const { return where_; }

private:
    std::string message_;
    SourcePosition where_;
};

} // namespace mps
