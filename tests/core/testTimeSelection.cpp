#include "core/TimeSelection.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace mps;
namespace fs = std::filesystem;

namespace {

const std::vector<TimeDirectory> available{
    {0, "0"}, {0.1, "0.1"}, {0.2, "0.2"}, {0.30000000000000004, "0.3"}, {0.5, "0.5"}, {1, "1"}, {2.5, "2.5"}};

std::vector<std::string> select(const TimeSelectionOptions& options,
                                const std::vector<TimeDirectory>& times = available)
{
    std::vector<std::string> names;
    for (const auto& time : selectTimes(times, options)) {
        names.push_back(time.name);
    }
    return names;
}

using Names = std::vector<std::string>;

} // namespace

TEST_CASE("without options every time is selected", "[TimeSelection]")
{
    CHECK(select({}) == Names{"0", "0.1", "0.2", "0.3", "0.5", "1", "2.5"});
    CHECK(select({.time = "", .latestTime = false, .noZero = true}) ==
          Names{"0.1", "0.2", "0.3", "0.5", "1", "2.5"});
    CHECK(select({}, {}).empty());
}

TEST_CASE("-time takes single times and inclusive ranges", "[TimeSelection]")
{
    CHECK(select({.time = "0.1"}) == Names{"0.1"});
    CHECK(select({.time = "0.1,0.5"}) == Names{"0.1", "0.5"});
    CHECK(select({.time = "0.2:0.5"}) == Names{"0.2", "0.3", "0.5"});
    CHECK(select({.time = ":0.2"}) == Names{"0", "0.1", "0.2"});
    CHECK(select({.time = "1:"}) == Names{"1", "2.5"});
    CHECK(select({.time = "0.1,0.2:0.5"}) == Names{"0.1", "0.2", "0.3", "0.5"});
    CHECK(select({.time = "0.1 2.5; 0.5"}) == Names{"0.1", "0.5", "2.5"});  // blanks and ';' separate too
    CHECK(select({.time = "1e-1"}) == Names{"0.1"});                        // matched by value
    CHECK(select({.time = "0.6:0.9"}).empty());                              // a range may be empty
    CHECK(select({.time = "0.5,0.1:0.2,0.5"}) == Names{"0.1", "0.2", "0.5"}); // each time once, in order
}

TEST_CASE("-latestTime and -noZero", "[TimeSelection]")
{
    CHECK(select({.time = "", .latestTime = true}) == Names{"2.5"});
    CHECK(select({.time = "0.1", .latestTime = true}) == Names{"0.1", "2.5"});
    CHECK(select({.time = ":0.1", .latestTime = false, .noZero = true}) == Names{"0.1"});
    // Named explicitly, 0 stays even with -noZero.
    CHECK(select({.time = "0,1", .latestTime = false, .noZero = true}) == Names{"0", "1"});
    CHECK(select({.time = "", .latestTime = true}, {}).empty());
    CHECK(select({.time = "", .latestTime = true, .noZero = true}, {{0, "0"}}).empty());
}

TEST_CASE("a single time must exist", "[TimeSelection]")
{
    CHECK_THROWS_WITH(select({.time = "0.25"}),
                      "-time '0.25': there is no time folder for time 0.25; available times: "
                      "0 0.1 0.2 0.3 0.5 1 2.5");
    CHECK_THROWS_WITH(select({.time = "0.1,7"}, {{0.1, "0.1"}}),
                      "-time '0.1,7': there is no time folder for time 7; available times: 0.1");
    CHECK_THROWS_WITH(select({.time = "0"}, {}),
                      "-time '0': there is no time folder for time 0; available times: none");

    std::vector<TimeDirectory> many;
    for (int i = 0; i < 40; ++i) {
        many.push_back({static_cast<double>(i), std::to_string(i)});
    }
    CHECK_THROWS_WITH(select({.time = "100"}, many),
                      "-time '100': there is no time folder for time 100; available times: "
                      "0 1 2 3 4 ... (30 more) 35 36 37 38 39");
}

TEST_CASE("malformed -time arguments", "[TimeSelection]")
{
    const std::string expected = "' is not a time or a range (expected e.g. 0.1, 0.2:0.5, :0.5 or 0.2:)";
    CHECK_THROWS_WITH(select({.time = "abc"}), "-time 'abc': 'abc" + expected);
    CHECK_THROWS_WITH(select({.time = "0.1,x:2"}), "-time '0.1,x:2': 'x:2" + expected);
    CHECK_THROWS_WITH(select({.time = ":"}), "-time ':': ':" + expected);
    CHECK_THROWS_WITH(select({.time = "1:2:3"}), "-time '1:2:3': '1:2:3" + expected);
    CHECK_THROWS_WITH(select({.time = "0.1s"}), "-time '0.1s': '0.1s" + expected);
    CHECK_THROWS_WITH(select({.time = "0.5:0.2"}),
                      "-time '0.5:0.2': the range '0.5:0.2' is empty (its start is after its end)");
    CHECK_THROWS_WITH(select({.time = " , "}), "-time ' , ': no time or range given");
}

TEST_CASE("selectCaseTimes names the case when it has no time folder or none is selected", "[TimeSelection]")
{
    const fs::path root = fs::temp_directory_path() / "mpsSelectCaseTimes";
    fs::remove_all(root);
    fs::create_directories(root / "system");
    const Case simulationCase(root);
    CHECK_THROWS_WITH(selectCaseTimes(simulationCase, {}), "no time folders in case " + root.string());

    fs::create_directories(root / "0");
    fs::create_directories(root / "0.5");
    CHECK_THROWS_WITH(selectCaseTimes(simulationCase, {.time = ":0.1", .noZero = true}),
                      "no time folder of case " + root.string() + " matches the time selection");
    const auto latest = selectCaseTimes(simulationCase, {.time = "", .latestTime = true});
    REQUIRE(latest.size() == 1);
    CHECK(latest[0].name == "0.5");
    fs::remove_all(root);
}
