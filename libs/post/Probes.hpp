#pragma once
// Description
//     OpenFOAM's `probes` function object for particles: scalar and vector particle
//     fields at fixed points, one file per field, postProcessing/<name>/<startTime>/<field>
//     in OpenFOAM's layout (post/SampleFile.hpp). The value at a point comes from the
//     fluid particles within `radius` of it by one of the methods of
//     post/PointSampler.hpp; a point with too little fluid around it is written as `nan`,
//     and a note line in each file's header says so and gives the threshold.
//     A restart writes into the folder of its own start time, so earlier output is kept.
//     With method wallSensor a `face` sub-dictionary adds, for every scalar field f, the
//     mean over each sensor's finite face (post/SensorFace.hpp) in the file `<f>Face`
//     beside the point values, as a transducer of that size would read it.
//
//     Errors (all naming the dictionary and keyword): a field that the particles do not
//     have or that is not a scalar or vector field, an unknown method, a probe outside the
//     lattice bounds of constant/lattice (enlarged by one l0, so sensors on the walls are
//     inside), a non-positive radius.
//
// Usage (system/controlDict, functions)
//     probes
//     {
//         type            probes;
//         fields          (p U);
//         probeLocations  ((1.61 0.003 0) (1.61 0.015 0));
//         method          wallSensor;       // weightedAverage (default) | kernelNormalised | wallSensor
//         radius          2.1;              // in l0 (default 2.1, the number-density radius)
//         minParticles    1;                // optional; default: see post/PointSampler.hpp
//         face            { diameter 0.0045; normal (-1 0 0); }   // optional, wallSensor only
//         frame           tank;             // optional: move with this rigid body (BodyFrame.hpp)
//         writeControl    timeStep;
//         writeInterval   1;
//     }

#include "numerics/functionObjects/FunctionObject.hpp"
#include "post/BodyFrame.hpp"
#include "post/PointSampler.hpp"
#include "post/SensorFace.hpp"
#include "post/SampleFile.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mps::post {

class Probes : public numerics::FunctionObject {
public:
    explicit Probes(const numerics::FunctionObjectSetup& setup);

    void sample(const numerics::ParticleState& state) override;

    const PointSampler& sampler() const { return sampler_; }
    const std::vector<std::string>& fields() const { return fields_; }

private:
    // Opens the files on the first write, once the particles' fields are known.
    void openFiles(const ParticleFields& particles);
    std::vector<std::string> headerNotes() const;

    Dictionary dict_;  // kept for error messages about `fields`
    std::filesystem::path folder_;
    int precision_;
    std::vector<std::string> fields_;
    PointSampler sampler_;
    std::optional<SensorFace> face_;
    BodyFrame frame_;
    std::vector<Vector> reference_;  // the locations as given (in the frame's reference configuration)
    std::vector<std::unique_ptr<SampleFile>> files_;  // one per field, in fields_ order
    std::vector<std::unique_ptr<SampleFile>> faceFiles_;  // with a face: one per field, in fields_ order
};

} // namespace mps::post
