#pragma once
// Description
//     Free-surface elevation along vertical lines, as wave gauges measure it (OpenFOAM's
//     interfaceHeight, DualSPHysics's gauges). The vertical is y, in 2D and 3D (gravity
//     along -y, as the generator lays out tanks); a gauge is the vertical line through its
//     location at x (and z in 3D), and its reading is the height of the water surface
//     above the location (put the location on the bed to read the water depth).
//
//       connected      (default) the fluid particles whose horizontal distance to the line
//                      is below halfWidth form the column; from its lowest particle, which
//                      must lie within connectDistance of the location (else the gauge is
//                      dry and reads 0), climb while the next particle up is at most
//                      connectDistance higher. The surface is half a spacing above the
//                      highest particle reached (a particle stands for a cell of size l0),
//                      so drops and spray above an air gap are not counted.
//       numberDensity  the fluid number density n(y) = sum w(r_j) on the line (support
//                      `radius`), sampled every l0/4 upwards from the location; the surface
//                      is where n first falls below threshold * n0, interpolated linearly
//                      between the two samples around it. The wet region must start within
//                      connectDistance of the location, else the gauge reads 0.
//
//     Defaults, in l0: halfWidth 1, connectDistance 2.1 (particles farther apart than the
//     number-density radius do not interact), radius 2.1; threshold 0.5 (a point on a
//     flat surface sees half a neighbourhood).

#include "core/ParticleFields.hpp"
#include "core/Selector.hpp"
#include "core/Types.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace mps::post {

enum class GaugeMethod { connected, numberDensity };

const Selector<GaugeMethod>& gaugeMethods();  // connected | numberDensity

struct WaveGaugeSettings {
    int dimension = 2;
    scalar l0 = 0;
    GaugeMethod method = GaugeMethod::connected;
    scalar halfWidth = 0;        // all lengths in metres
    scalar connectDistance = 0;
    scalar radius = 0;           // numberDensity only
    scalar threshold = 0.5;      // numberDensity only, fraction of n0

    // The defaults above for this lattice.
    static WaveGaugeSettings defaults(int dimension, scalar l0);
};

class WaveGaugeSampler {
public:
    WaveGaugeSampler(std::vector<Vector> locations, const WaveGaugeSettings& settings);

    const std::vector<Vector>& locations() const { return locations_; }
    // Samples at these locations from now on (gauges moving with a body).
    void moveTo(std::vector<Vector> locations) { locations_ = std::move(locations); }
    const WaveGaugeSettings& settings() const { return settings_; }

    // The surface height above each location.
    std::vector<scalar> heights(const ParticleFields& particles) const;

private:
    // The fluid particles near gauge g's line, sorted by height.
    std::vector<std::size_t> column(const ParticleFields& particles, std::size_t g,
                                    scalar horizontalReach) const;
    scalar connectedHeight(const ParticleFields& particles, std::size_t g) const;
    scalar numberDensityHeight(const ParticleFields& particles, std::size_t g) const;

    std::vector<Vector> locations_;
    WaveGaugeSettings settings_;
    scalar n0_ = 0;
};

} // namespace mps::post
