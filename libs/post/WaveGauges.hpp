#pragma once
// Description
//     Wave gauges as a function object: the free-surface height above each location
//     (post/WaveGaugeSampler.hpp), written to postProcessing/<name>/<startTime>/height in
//     the probes layout, with `# Gauge i (x y z)` location lines and a note line giving the
//     method. A dry gauge reads 0. Locations outside the lattice bounds (enlarged by l0)
//     are an error. Named after DualSPHysics's gauges; OpenFOAM's `interfaceHeight` is
//     accepted as a synonym of the type, with the same keywords.
//
// Usage (system/controlDict, functions): Lobovsky et al.'s gauges H1-H4, on the bed
//     gauges
//     {
//         type            waveGauges;
//         locations       ((0.3 0 0) (0.865 0 0) (1.114 0 0) (1.3625 0 0));
//         method          connected;   // connected (default) | numberDensity
//         halfWidth       1;           // in l0
//         connectDistance 2.1;         // in l0
//         radius          2.1;         // numberDensity: support radius, in l0
//         threshold       0.5;         // numberDensity: fraction of n0
//         frame           tank;        // optional: move with this rigid body (BodyFrame.hpp)
//         writeControl    timeStep;
//         writeInterval   10;
//     }

#include "numerics/functionObjects/FunctionObject.hpp"
#include "post/BodyFrame.hpp"
#include "post/SampleFile.hpp"
#include "post/WaveGaugeSampler.hpp"

#include <memory>

namespace mps::post {

class WaveGauges : public numerics::FunctionObject {
public:
    explicit WaveGauges(const numerics::FunctionObjectSetup& setup);

    void sample(const numerics::ParticleState& state) override;

    const WaveGaugeSampler& sampler() const { return sampler_; }

private:
    std::filesystem::path folder_;
    int precision_;
    WaveGaugeSampler sampler_;
    BodyFrame frame_;
    std::vector<Vector> reference_;  // the locations as given (in the frame's reference configuration)
    std::unique_ptr<SampleFile> file_;
};

} // namespace mps::post
