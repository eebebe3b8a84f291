// Every bad generateDict is an error naming the file, the line and the entry at fault.

#include "GenerateHelpers.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace mps;
using namespace mps::test;

namespace {

struct BadInput {
    std::string text;
    int line;
    std::string message;
};

std::string errorOf(const std::string& text)
{
    try {
        generate(text);
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

// Shapes start on line 5 of generateDict(...) without extra entries.
const std::string fluidColumn = "column { type box; role fluid; min (0 0); max (0.4 0.3); }\n";

} // namespace

TEST_CASE("bad generateDicts give the file, line and entry", "[geometry][errors]")
{
    const std::vector<BadInput> cases = {
        {"l0 0;\ndimension 2;\nshapes { " + fluidColumn + "}\n", 1,
         "keyword 'l0' in dictionary 'generateDict': expected a positive lattice spacing, found 0"},
        {"l0 -0.1;\ndimension 2;\nshapes { " + fluidColumn + "}\n", 1, "expected a positive lattice spacing, found -0.1"},
        {"l0 0.1;\ndimension 4;\nshapes { " + fluidColumn + "}\n", 2,
         "keyword 'dimension' in dictionary 'generateDict': expected 2 or 3, found 4"},
        {"l0 0.1;\ndimension 2;\nshapes\n{\n}\n", 3,
         "keyword 'shapes' in dictionary 'generateDict': expected at least one shape"},
        {"l0 0.1;\ndimension 2;\nshapes\n{\n    tank 3;\n}\n", 5,
         "keyword 'tank' in dictionary 'generateDict.shapes': expected a shape sub-dictionary"},
        {"lo 0.1;\nl0 0.1;\ndimension 2;\nshapes { " + fluidColumn + "}\n", 0,
         "unknown keyword 'lo' in dictionary 'generateDict'"},
        {generateDict(0.1, 2, "column { type boxx; role fluid; min (0 0); max (0.4 0.3); }\n"), 5,
         "keyword 'type' in dictionary 'generateDict.shapes.column': unknown shape type 'boxx'; valid names: box "
         "cylinder polygon stl tank; did you mean 'box'?"},
        {generateDict(0.1, 2, fluidColumn + "wall { type box; role wal; min (0 0); max (0.4 0.3); }\n"), 6,
         "unknown role 'wal'; valid names: fluid wall; did you mean 'wall'?"},
        {generateDict(0.1, 2, "column { type box; role fluid; mins (0 0); max (0.4 0.3); }\n"), 0,
         "unknown keyword 'mins' in dictionary 'generateDict.shapes.column'; did you mean 'min'?"},
        {generateDict(0.1, 2, "column { type box; role fluid; min (0 0.3); max (0.4 0.3); }\n"), 5,
         "keyword 'max' in dictionary 'generateDict.shapes.column': max must be greater than min along every axis, "
         "but along y max is 0.3 and min is 0.3"},
        {generateDict(0.1, 3, "column { type box; role fluid; min (0 0 0.2); max (0.4 0.3 0.1); }\n"), 5,
         "along z max is 0.1"},
        {generateDict(0.1, 2, "column { type box; role fluid; min (0 0 1); max (0.4 0.3); }\n"), 5,
         "keyword 'min' in dictionary 'generateDict.shapes.column': the z component must be 0 (or left out) in a 2D case"},
        {generateDict(0.1, 2, "column { type box; role fluid; min (0 0); max (0.4 x); }\n"), 5,
         "expected a point (x y) or (x y 0), found 'x'"},
        {generateDict(0.1, 2, "first { type box; role wall; min (-1 -1); max (1 1); }\n" + fluidColumn), 6,
         "fluid shape 'column' keeps no fluid particle: all its 12 sites are taken by other shapes"},
        {generateDict(0.1, 2, "thin { type box; role fluid; min (0.01 0.01); max (0.04 0.5); }\n", "origin (0 0);\n"), 6,
         "shape 'thin' holds no lattice site"},
        {generateDict(0.1, 2, "tank { type tank; role fluid; min (0 0); max (1 1); layers 1; }\n"), 5,
         "keyword 'role' in dictionary 'generateDict.shapes.tank': a tank is made of wall particles"},
        {generateDict(0.1, 2, "tank { type tank; role wall; min (0 0); max (1 1); layers 0; }\n"), 5,
         "keyword 'layers' in dictionary 'generateDict.shapes.tank': expected at least 1 wall layer, found 0"},
        {generateDict(0.1, 2, "tank { type tank; role wall; min (0 0); max (1 1); layers 2; sides (left rightt); }\n"), 5,
         "unknown side of a 2D tank 'rightt'; valid names: bottom left right top; did you mean 'right'?"},
        {generateDict(0.1, 2, "tank { type tank; role wall; min (0 0); max (1 1); layers 2; sides (front); }\n"), 5,
         "unknown side of a 2D tank 'front'; valid names: bottom left right top"},
        {generateDict(0.1, 2,
                      "tank\n{\n type tank; role wall; min (0 0); max (1 1); layers 2;\n sides (left);\n top open;\n}\n"),
         9, "keyword 'top' in dictionary 'generateDict.shapes.tank': give either 'top' or 'sides', not both"},
        {generateDict(0.1, 2, "tank { type tank; role wall; min (0 0); max (1 1); layers 1; top ajar; }\n"), 5,
         "unknown tank top 'ajar'; valid names: closed open"},
        {generateDict(0.1, 2, "tank { type tank; role wall; min (0 0); max (0.04 1); layers 1; }\n" + fluidColumn), 5,
         "tank 'tank': its inner space holds no lattice site along x"},
        {generateDict(0.1, 2, "p { type polygon; role wall; points ((0 0) (1 0)); }\n"), 5,
         "keyword 'points' in dictionary 'generateDict.shapes.p': a polygon needs at least 3 points, found 2"},
        {generateDict(0.1, 2, "p { type polygon; role wall; points ((0 0) (1 0) (2 0) (3 0)); }\n"), 5,
         "the outline encloses no area"},
        {generateDict(0.1, 2, "p { type polygon; role wall; points ((0 0) (1 0) (1 0) (0 1)); }\n"), 5,
         "point 2 and point 3 are the same: the outline has an edge of zero length"},
        {generateDict(0.1, 2,
                      fluidColumn + "bowtie\n{\n type polygon; role wall;\n points ((0 0) (2 1) (2 0) (0 2));\n}\n"),
         9,
         "the outline crosses itself: the edge from point 1 to point 2 meets the edge from point 3 to point 4"},
        {generateDict(0.1, 2, "p { type polygon; role wall; points ((0 0) (2 0) (1 0) (1 1)); }\n"), 5,
         "the outline folds back on itself at point 2"},
        {generateDict(0.1, 2, "p { type polygon; role wall; points 4((0 0) (1 0) (0 1)); }\n"), 5,
         "the list is counted as 4 points but holds 3"},
        {generateDict(0.1, 3, "p { type polygon; role wall; points ((0 0) (1 0) (0 1)); }\n"), 5,
         "keyword 'type' in dictionary 'generateDict.shapes.p': polygon shapes are 2D only, but the case has dimension 3"},
        {generateDict(0.1, 2, "p { type polygon; role fluid; fill no; layers 1; points ((0 0) (1 0) (0 1)); }\n"), 5,
         "keyword 'fill' in dictionary 'generateDict.shapes.p': a fluid polygon must be filled"},
        {generateDict(0.1, 2, "p { type polygon; role wall; layers 2; points ((0 0) (1 0) (0 1)); }\n"), 5,
         "'layers' sets the band of an unfilled polygon (fill no)"},
        {generateDict(0.1, 3, "c { type cylinder; role wall; point1 (0 0 0); point2 (0 1 0); radius 0; }\n"), 5,
         "keyword 'radius' in dictionary 'generateDict.shapes.c': expected a positive radius, found 0"},
        {generateDict(0.1, 3, "c { type cylinder; role wall; point1 (0 0 0); point2 (0 1 0); radius -0.2; }\n"), 5,
         "expected a positive radius, found -0.2"},
        {generateDict(0.1, 3, "c\n{\n type cylinder; role wall; radius 0.2;\n point1 (1 2 3);\n point2 (1 2 3);\n}\n"), 9,
         "keyword 'point2' in dictionary 'generateDict.shapes.c': point1 and point2 are the same point: the "
         "cylinder's axis has no length"},
        {generateDict(0.1, 2, "c { type cylinder; role wall; point1 (0 0); point2 (0 1); radius 0.2; }\n"), 5,
         "keyword 'point1' in dictionary 'generateDict.shapes.c': a 2D cylinder is a disc, its axis normal to the "
         "plane: give its centre (x y) and radius"},
        {generateDict(0.1, 3, "c { type cylinder; role wall; centre (0 0 0); radius 0.2; }\n"), 5,
         "keyword 'centre' in dictionary 'generateDict.shapes.c': a 3D cylinder is given by its axis"},
        {generateDict(0.1, 2, "c { type cylinder; role fluid; centre (0 0); radius 0.2; fill no; layers 2; }\n"), 5,
         "keyword 'fill' in dictionary 'generateDict.shapes.c': a fluid cylinder must be filled"},
        {generateDict(0.1, 2, "c { type cylinder; role wall; centre (0 0); radius 0.2; fill no; layers 0; }\n"), 5,
         "keyword 'layers' in dictionary 'generateDict.shapes.c': expected at least 1 layer, found 0"},
    };
    for (const auto& bad : cases) {
        INFO(bad.text);
        const std::string what = errorOf(bad.text);
        CHECK_THAT(what, Catch::Matchers::Contains(bad.message));
        if (bad.line > 0) {
            CHECK_THAT(what, Catch::Matchers::StartsWith("system/generateDict:" + std::to_string(bad.line) + ": "));
        } else {
            CHECK_THAT(what, Catch::Matchers::StartsWith("system/generateDict"));
        }
    }
}
