#pragma once
// Helpers shared by the dictionary tests: the what() of the mps::Error an action throws.

#include "core/Dictionary.hpp"

#include <catch2/catch.hpp>

#include <string>

namespace mps::test {

// The full message (position included) of the mps::Error `action` throws; fails the test
// when it throws nothing or something else.
template <class Action>
std::string errorMessage(Action&& action)
{
    try {
        action();
    } catch (const Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        FAIL("threw a std::exception that is not an mps::Error: " << e.what());
    }
    FAIL("no mps::Error was thrown");
    return {};
}

// The message of parsing `text` as the file `fileName`.
inline std::string parseError(const std::string& text, const std::string& fileName = "system/testDict")
{
    return errorMessage([&] { Dictionary::parse(text, fileName); });
}

} // namespace mps::test
