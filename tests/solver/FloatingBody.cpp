// Floating bodies (the rigidBodies model's `motion floating`): a box held fixed under water
// feels Archimedes' buoyancy (in 2D and 3D), and about a centre of mass off its centroid
// the moment of it; a box of half the water's density placed at the draft of its weight stays there,
// in 2D and free in all six degrees of freedom in 3D. Cases made by mpsGenerate: still water
// 0.2 m deep at l0 = 0.01 m in a tank 1 m wide (as tutorials/floatingBox), and at l0 = 0.02 m in
// 3D, with the default method.

#include "TankCase.hpp"
#include "../RigidBodyStateFile.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

using namespace mps;

namespace {

constexpr scalar g = 9.81;
constexpr scalar rho = 1000;

void writeFile(const std::filesystem::path& root, const std::string& path, const std::string& text)
{
    const std::string object = std::filesystem::path(path).filename().string();
    std::filesystem::create_directories((root / path).parent_path());
    Dictionary::parse(text, object).writeFile(root / path, "dictionary", object);
}

// 2D: still water 0.2 m deep in a tank 1 m wide at l0 = 0.01 m, with the wall box `box`
// (its generateDict entries).
std::string stillWater2D(const std::string& box)
{
    return "l0 0.01;\ndimension 2;\nshapes\n{\n"
           "tank { type tank; role wall; min (0 0 0); max (1 0.4 0); layers 3; top open; }\n"
           "box { type box; role wall; " + box + " }\n"
           "water { type box; role fluid; min (0 0 0); max (1 0.2 0); }\n}\n";
}

// The case of generateDict `geometry` (with a shape `box`) floating the box by `body` (its
// rigidBodiesCoeffs entries), run to endTime; the body's state every step in
// postProcessing/bodies/0/box.dat.
test::RunResult runBox(const std::filesystem::path& root, const std::string& geometry, const std::string& body,
                       scalar endTime)
{
    std::filesystem::remove_all(root);
    writeFile(root, "system/generateDict", geometry);
    writeFile(root, "constant/g", "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n");
    writeFile(root, "constant/physicalProperties", "rho 1000;\n");
    writeFile(root, "constant/mpsModels",
              "models (gravity rigidBodies collision shifting);\n"
              "rigidBodiesCoeffs { box { shapes (box); " + body + " } }\n");
    std::ostringstream control;
    control << "startFrom latestTime;\nstartTime 0;\nstopAt endTime;\nendTime " << endTime << ";\n"
            << "deltaT 0.001;\nwriteControl adjustableRunTime;\nwriteInterval " << endTime << ";\n"
            << "writeFormat binary;\nwritePrecision 10;\ntimeFormat general;\ntimePrecision 6;\n"
            << "adjustTimeStep yes;\nmaxCo 0.2;\nmaxDeltaT 0.001;\n"
            << "functions { bodies { type rigidBodyState; } }\n";
    writeFile(root, "system/controlDict", control.str());
    writeFile(root, "system/mpsSchemes", "");
    writeFile(root, "system/mpsSolution",
              "pressure { solver PCG; preconditioner diagonal; tolerance 1e-9; maxIter 2000; maxFailures 10; }\n");
    const auto generated = test::runTool("mpsGenerate", root);
    INFO(generated.tail());
    REQUIRE(generated.exitCode == 0);
    return test::runTool("mpsSolve", root);
}

std::vector<std::vector<scalar>> stateRows(const std::filesystem::path& root)
{
    return test::rigidBodyStateRows(root / "postProcessing" / "bodies" / "0" / "box.dat");
}

// Mean of column `c` over the rows after `start`.
scalar meanAfter(const std::vector<std::vector<scalar>>& rows, std::size_t c, scalar start)
{
    scalar sum = 0;
    int count = 0;
    for (const auto& row : rows) {
        if (row[0] >= start) {
            sum += row[c];
            ++count;
        }
    }
    return sum / count;
}

// The extremes of a floating body's motion over its state rows: the lowest and highest centre
// (y), the fastest centre speed and the largest rotation (degrees).
struct Excursion {
    scalar lowest = 1, highest = 0, fastest = 0, turned = 0;
};

Excursion excursion(const std::vector<std::vector<scalar>>& rows)
{
    Excursion e;
    for (const auto& row : rows) {
        e.lowest = std::min(e.lowest, row[2]);
        e.highest = std::max(e.highest, row[2]);
        e.fastest = std::max(e.fastest, std::sqrt(row[7] * row[7] + row[8] * row[8] + row[9] * row[9]));
        e.turned = std::max(e.turned, std::sqrt(row[4] * row[4] + row[5] * row[5] + row[6] * row[6]));
    }
    return e;
}

} // namespace

TEST_CASE("a box held under still water feels Archimedes' buoyancy", "[solver][rigidBodies][floating]")
{
    // 0.1 m x 0.05 m (50 cells), its top 0.05 m under the surface, held by its constraints;
    // the water settles within 0.1 s (tests/solver/StillTank.cpp), the force is averaged after.
    const scalar buoyancy = rho * g * 0.1 * 0.05;
    const std::string hold = "fixedTranslation (x y); fixedRotation yes;";
    const std::string box = "min (0.45 0.1 0); max (0.55 0.15 0);";
    SECTION("in 2D, about a centre of mass 2 cm left of the centroid: the weight of the water it displaces "
            "and that force's moment")
    {
        const auto root = test::scratchCase("submergedBox");
        const auto run = runBox(root, stillWater2D(box),
                                "motion floating; density 2000; centreOfMass (0.48 0.125 0); " + hold, 0.25);
        INFO(run.tail());
        REQUIRE(run.exitCode == 0);
        const auto rows = stateRows(root);
        CHECK(std::abs(meanAfter(rows, 14, 0.1) / buoyancy - 1) < 0.02);
        CHECK(std::abs(meanAfter(rows, 13, 0.1)) < 0.01 * buoyancy);
        // r x F with r = (0.02, 0) from the centre of mass to the centroid and F = (0, B).
        CHECK(std::abs(meanAfter(rows, 18, 0.1) / (0.02 * buoyancy) - 1) < 0.02);
        CHECK(rows.back()[2] == Approx(0.125).margin(1e-12));  // held where it was made
    }
    SECTION("in 3D: a box 0.08 x 0.06 x 0.08 m (48 cells at l0 = 0.02 m) under 0.08 m of water in a tank "
            "0.24 x 0.16 m")
    {
        const auto root = test::scratchCase("submergedBox3D");
        const std::string geometry =
            "l0 0.02;\ndimension 3;\nshapes\n{\n"
            "tank { type tank; role wall; min (0 0 0); max (0.24 0.26 0.16); layers 3; top open; }\n"
            "box { type box; role wall; min (0.08 0.06 0.04); max (0.16 0.12 0.12); }\n"
            "water { type box; role fluid; min (0 0 0); max (0.24 0.2 0.16); }\n}\n";
        const auto run = runBox(root, geometry, "motion floating; density 2000; " + hold, 0.2);
        INFO(run.tail());
        REQUIRE(run.exitCode == 0);
        const auto rows = stateRows(root);
        const scalar buoyancy3D = rho * g * 0.08 * 0.06 * 0.08;
        CHECK(std::abs(meanAfter(rows, 14, 0.1) / buoyancy3D - 1) < 0.02);
        for (const std::size_t c : {13, 15}) {
            CHECK(std::abs(meanAfter(rows, c, 0.1)) < 0.01 * buoyancy3D);
        }
        for (const std::size_t c : {16, 17, 18}) {
            CHECK(std::abs(meanAfter(rows, c, 0.1)) < 0.01 * buoyancy3D * 0.08);
        }
    }
}

TEST_CASE("a box of half the water's density at the draft of its weight stays there", "[solver][rigidBodies][floating]")
{
    // 0.1 m x 0.05 m at density 500: draft 0.025 m below the surface particles' centres
    // (p = 0 there, l0/2 below the water box's top), so its bottom is at y = 0.17 m.
    const auto root = test::scratchCase("floatingBox");
    const auto run = runBox(root, stillWater2D("min (0.45 0.17 0); max (0.55 0.22 0);"), "motion floating; density 500;",
                            0.6);
    INFO(run.tail());
    REQUIRE(run.exitCode == 0);
    const auto rows = stateRows(root);
    const Excursion e = excursion(rows);
    // For 0.6 s, the centre stays within 2 % of the draft (0.5 mm) of 0.195 m, the box at rest as
    // still water is (2 % of sqrt(g h)), upright within a degree.
    CHECK(e.lowest > 0.195 - 0.02 * 0.025);
    CHECK(e.highest < 0.195 + 0.02 * 0.025);
    CHECK(e.fastest < 0.02 * std::sqrt(g * 0.05));
    CHECK(e.turned < 1);
    // The water carries its weight.
    CHECK(std::abs(meanAfter(rows, 14, 0.2) / (500 * g * 0.1 * 0.05) - 1) < 0.02);
}

TEST_CASE("in 3D, a box of half the water's density at the draft of its weight stays there, upright",
          "[solver][rigidBodies][floating][3D]")
{
    // Six degrees of freedom: a box 0.08 x 0.06 x 0.08 m (4 x 3 x 4 cells at l0 = 0.02 m) at
    // density 500 in a tank 0.32 x 0.32 m with 0.2 m of water; p = 0 at the surface
    // particles' centres, y = 0.19 m, l0/2 below the water box's top, so the draft of 0.03 m
    // puts its bottom at y = 0.16 m and its centre at 0.19 m.
    const auto root = test::scratchCase("floatingBox3D");
    const std::string geometry =
        "l0 0.02;\ndimension 3;\nshapes\n{\n"
        "tank { type tank; role wall; min (0 0 0); max (0.32 0.3 0.32); layers 3; top open; }\n"
        "box { type box; role wall; min (0.12 0.16 0.12); max (0.2 0.22 0.2); }\n"
        "water { type box; role fluid; min (0 0 0); max (0.32 0.2 0.32); }\n}\n";
    const auto run = runBox(root, geometry, "motion floating; density 500;", 0.4);
    INFO(run.tail());
    REQUIRE(run.exitCode == 0);
    const auto rows = stateRows(root);
    const Excursion e = excursion(rows);
    CAPTURE(e.lowest, e.highest, e.fastest, e.turned);
    // As in 2D: for 0.4 s the centre within 2 % of the draft of 0.19 m, the box at rest as
    // still water is (2 % of sqrt(g h)), upright within a degree.
    CHECK(e.lowest > 0.19 - 0.02 * 0.03);
    CHECK(e.highest < 0.19 + 0.02 * 0.03);
    CHECK(e.fastest < 0.02 * std::sqrt(g * 0.06));
    CHECK(e.turned < 1);
    // The water carries its weight.
    CHECK(std::abs(meanAfter(rows, 14, 0.2) / (500 * g * 0.08 * 0.06 * 0.08) - 1) < 0.02);
}
