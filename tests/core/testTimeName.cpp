// Time folder names must be the ones OpenFOAM prints: OpenFOAM streams the value into an
// ostringstream with the chosen floatfield and precision, which C++ defines as printf's
// %.<p>g, %.<p>f and %.<p>e. The tests check literal names seen in OpenFOAM cases and,
// for many values and precisions, agreement with those printf conversions.

#include "core/TimeName.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <vector>

using mps::TimeFormat;
using mps::timeName;

namespace {

std::string printed(const char* conversion, int precision, double value)
{
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, conversion, precision, value);
    return buffer;
}

} // namespace

TEST_CASE("general time names as OpenFOAM writes them", "[TimeName]")
{
    CHECK(timeName(0) == "0");
    CHECK(timeName(0.01) == "0.01");
    CHECK(timeName(1e-5) == "1e-05");
    CHECK(timeName(0.1) == "0.1");
    CHECK(timeName(1.5) == "1.5");
    CHECK(timeName(100) == "100");
    CHECK(timeName(0.005) == "0.005");
    CHECK(timeName(0.0001) == "0.0001");
    CHECK(timeName(123456) == "123456");
    CHECK(timeName(1234567) == "1.23457e+06");
    CHECK(timeName(1e6) == "1e+06");
    // Accumulated round-off disappears at the default precision...
    CHECK(timeName(0.1 + 0.1 + 0.1) == "0.3");
    // ...and shows at full precision, which is why OpenFOAM defaults to 6.
    CHECK(timeName(0.1 + 0.1 + 0.1, TimeFormat::general, 17) == "0.30000000000000004");
    CHECK(timeName(0.123456789, TimeFormat::general, 3) == "0.123");
    CHECK(timeName(2.5, TimeFormat::general, 1) == "2");  // round half to even, as printf
    CHECK(timeName(-0.25) == "-0.25");
}

TEST_CASE("fixed and scientific time names", "[TimeName]")
{
    CHECK(timeName(0.1, TimeFormat::fixed, 3) == "0.100");
    CHECK(timeName(0, TimeFormat::fixed, 3) == "0.000");
    CHECK(timeName(12.5, TimeFormat::fixed, 1) == "12.5");
    CHECK(timeName(1e-5, TimeFormat::fixed, 6) == "0.000010");
    CHECK(timeName(0.1, TimeFormat::scientific, 3) == "1.000e-01");
    CHECK(timeName(0, TimeFormat::scientific, 1) == "0.0e+00");
    CHECK(timeName(2, TimeFormat::scientific, 6) == "2.000000e+00");
}

TEST_CASE("time names agree with printf's conversions for many values and precisions", "[TimeName]")
{
    const std::vector<double> values{0,     1e-5,    2.5e-4, 0.001,  0.005,      0.01,   0.0125,
                                     0.1,   1.0 / 3, 0.5,    0.999999, 0.9999999, 1,      1.5,
                                     2,     10,      99.95,  100,    123456.789, 1e6,    3.14159265358979,
                                     1e-12, 7e-8,    42.42,  1e15};
    int checked = 0;
    for (const int precision : {1, 3, 6, 8, 12}) {
        for (const double value : values) {
            for (int step = 0; step < 3; ++step) {
                // Also times reached by adding steps, as a solver does.
                const double time = value + step * 1e-4;
                CHECK(timeName(time, TimeFormat::general, precision) == printed("%.*g", precision, time));
                CHECK(timeName(time, TimeFormat::fixed, precision) == printed("%.*f", precision, time));
                CHECK(timeName(time, TimeFormat::scientific, precision) ==
                      printed("%.*e", precision, time));
                ++checked;
            }
        }
    }
    CHECK(checked == 5 * 25 * 3);
}
