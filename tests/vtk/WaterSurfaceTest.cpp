// The water's surface mesh: it closes round the particles' volume (a block, a ball) with
// their volume and area, drops are pieces of their own, no particles give no mesh.
#include "vtk/WaterSurface.hpp"

#include <catch2/catch.hpp>

#include <vtkPolyDataConnectivityFilter.h>

#include <cmath>

using namespace mps;

namespace {

const scalar l0 = 0.01;

// The lattice sites inside `inside`, centred at (i + 1/2) l0.
template <class Inside> std::vector<Vector> sites(int n, Inside inside)
{
    std::vector<Vector> points;
    for (int k = -n; k < n; ++k) {
        for (int j = -n; j < n; ++j) {
            for (int i = -n; i < n; ++i) {
                const Vector x((i + 0.5) * l0, (j + 0.5) * l0, (k + 0.5) * l0);
                if (inside(x)) {
                    points.push_back(x);
                }
            }
        }
    }
    return points;
}

} // namespace

TEST_CASE("the water surface of a block lies where its particles' volume ends", "[vtk][surface]")
{
    // 12 x 12 x 12 particles: a cube of side 12 l0. In the middle of a face the level lies
    // l0/2 beyond the outer centres, where the particles' volume ends; the kernel (radius
    // 2 l0) rounds the edges and corners, which takes some volume and area off (measured:
    // 3 % and 9 %).
    const scalar side = 12 * l0;
    const auto points = sites(6, [&](const Vector&) { return true; });
    REQUIRE(points.size() == 1728);
    const auto mesh = mps::vtk::waterSurface(points, l0);
    double bounds[6];
    mesh->GetBounds(bounds);
    for (int axis = 0; axis < 3; ++axis) {
        CHECK(bounds[2 * axis] == Approx(-side / 2).margin(0.05 * l0));
        CHECK(bounds[2 * axis + 1] == Approx(side / 2).margin(0.05 * l0));
    }
    const auto size = mps::vtk::measure(mesh);
    CAPTURE(size.volume / std::pow(side, 3), size.area / (6 * side * side));
    CHECK(size.volume < std::pow(side, 3));
    CHECK(size.volume > 0.95 * std::pow(side, 3));
    CHECK(size.area < 6 * side * side);
}

TEST_CASE("the water surface of a ball has a sphere's area, and its volume as the ball grows", "[vtk][surface]")
{
    // The kernel's rounding takes volume off a curved surface in proportion to its
    // curvature: measured 2.3 % at a radius of 8 l0, 0.7 % at 16 l0. The area is
    // that of the sphere of the particles' volume.
    scalar loss[2];
    for (const int n : {8, 16}) {
        const scalar radius = n * l0;
        const auto points = sites(n + 1, [&](const Vector& x) { return x.norm() < radius; });
        const scalar volume = static_cast<scalar>(points.size()) * l0 * l0 * l0;
        const scalar equivalent = std::cbrt(3 * volume / (4 * M_PI));
        const auto size = mps::vtk::measure(mps::vtk::waterSurface(points, l0));
        CAPTURE(n, points.size(), size.volume / volume, size.area / (4 * M_PI * equivalent * equivalent));
        CHECK(size.area == Approx(4 * M_PI * equivalent * equivalent).epsilon(0.01));
        loss[n / 16] = 1 - size.volume / volume;
    }
    CHECK(loss[0] < 0.03);
    CHECK(loss[1] > 0);
    CHECK(loss[1] < 0.6 * loss[0]);
}

TEST_CASE("a drop apart from the water is a closed piece of its own; no water, no mesh", "[vtk][surface]")
{
    auto points = sites(4, [&](const Vector& x) { return x.x() < 0; });
    const std::size_t water = points.size();
    // A drop of 2 x 2 x 2 particles 6 l0 beyond the water's side.
    for (int i = 0; i < 8; ++i) {
        points.emplace_back((6.5 + (i & 1)) * l0, (0.5 + ((i >> 1) & 1)) * l0, (0.5 + (i >> 2)) * l0);
    }
    auto pieces = vtkSmartPointer<vtkPolyDataConnectivityFilter>::New();
    pieces->SetInputData(mps::vtk::waterSurface(points, l0));
    pieces->SetExtractionModeToAllRegions();
    pieces->Update();
    CHECK(pieces->GetNumberOfExtractedRegions() == 2);
    CHECK(water == 4 * 8 * 8);
    CHECK(mps::vtk::measure(mps::vtk::waterSurface({}, l0)).triangles == 0);
}
