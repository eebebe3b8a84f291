#include "post/WaveGauges.hpp"

#include "post/SampleLocations.hpp"

namespace mps::post {

namespace {

scalar positiveInL0(const Dictionary& dict, const char* keyword, scalar defaultValue, scalar l0)
{
    const scalar value = dict.getOrDefault<scalar>(keyword, defaultValue);
    if (!(value > 0)) {
        throw dict.error(keyword, "expected a positive length (in units of l0)");
    }
    return value * l0;
}

WaveGaugeSettings readSettings(const Dictionary& dict, const CaseLattice& lattice)
{
    auto keywords = numerics::FunctionObject::commonKeywords();
    keywords.insert(keywords.end(),
                    {"locations", "method", "halfWidth", "connectDistance", "radius", "threshold", "frame"});
    dict.checkKeywords(keywords);

    auto settings = WaveGaugeSettings::defaults(lattice.dimension, lattice.l0);
    const scalar l0 = lattice.l0;
    settings.method = gaugeMethods().select(dict, "method", "connected");
    settings.halfWidth = positiveInL0(dict, "halfWidth", settings.halfWidth / l0, l0);
    settings.connectDistance = positiveInL0(dict, "connectDistance", settings.connectDistance / l0, l0);
    settings.radius = positiveInL0(dict, "radius", settings.radius / l0, l0);
    settings.threshold = dict.getOrDefault<scalar>("threshold", settings.threshold);
    if (!(settings.threshold > 0 && settings.threshold < 1)) {
        throw dict.error("threshold", "expected a fraction of n0 between 0 and 1");
    }
    return settings;
}

std::vector<Vector> readLocations(const Dictionary& dict, const CaseLattice& lattice)
{
    auto locations = dict.get<std::vector<Vector>>("locations");
    checkLocations(dict, "locations", "gauge", locations, lattice);
    return locations;
}

} // namespace

WaveGauges::WaveGauges(const numerics::FunctionObjectSetup& setup)
    : FunctionObject(setup),
      folder_(setup.outputFolder()),
      precision_(setup.writePrecision),
      sampler_([&] {
          auto settings = readSettings(setup.dict, setup.lattice);
          return WaveGaugeSampler(readLocations(setup.dict, setup.lattice), settings);
      }()),
      frame_(setup.dict, setup.simulationCase),
      reference_(sampler_.locations())
{
}

void WaveGauges::sample(const numerics::ParticleState& state)
{
    if (!file_) {
        const auto& settings = sampler_.settings();
        std::vector<std::string> notes{"Surface height above the location, method " +
                                       gaugeMethods().nameOf(settings.method) + "; 0 when dry"};
        if (frame_.moves()) {
            notes.push_back(frame_.note());
        }
        file_ = std::make_unique<SampleFile>(
            SampleFile::perLocation(folder_ / "height", "Gauge", reference_, precision_, notes));
    }
    if (frame_.moves()) {
        sampler_.moveTo(frame_.place(reference_, state));
    }
    file_->writeRow(state.time, sampler_.heights(state.particles));
}

} // namespace mps::post
