#pragma once
// Description
//     The free surface as an ordered outline: the free-surface particles chained into
//     polylines, for plots (CSV) and ParaView (VTK XML PolyData, .vtp, written here by
//     hand so libs/post does not link VTK).
//
//     Chaining (2D): a chain starts at the free-surface particle with the fewest
//     free-surface neighbours within linkDistance (an end of the outline; ties: the one
//     with the smallest x, then y) and repeatedly steps to the nearest particle not yet
//     chained within linkDistance; when there is none the chain ends and the next starts
//     from the remaining particles by the same rule. Separate fragments (splashes, drops)
//     become separate chains; a particle alone is a chain of one (a VTK vertex). In 3D a
//     surface is not a line: every particle is its own chain, written as points.
//     Default linkDistance: 2.1 l0 (the number-density radius).

#include "core/ParticleFields.hpp"
#include "core/Types.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace mps::post {

struct SurfaceOutline {
    std::vector<std::vector<Vector>> chains;  // each in order along the surface
};

SurfaceOutline orderSurface(const ParticleFields& particles, const std::vector<std::uint8_t>& flags,
                            int dimension, scalar linkDistance);

// `chain,x,y,z` with a header line, one row per point in chain order.
void writeOutlineCsv(const SurfaceOutline& outline, const std::filesystem::path& file, int precision);

// VTK XML PolyData (ascii): chains of two or more points as lines, single points as vertices,
// with a `chain` cell-data array.
void writeOutlineVtp(const SurfaceOutline& outline, const std::filesystem::path& file, int precision);

} // namespace mps::post
