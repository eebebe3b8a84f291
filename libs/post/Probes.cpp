#include "post/Probes.hpp"

#include "post/SampleLocations.hpp"

#include <algorithm>

namespace mps::post {

namespace {

std::vector<std::string> probeKeywords()
{
    auto keywords = numerics::FunctionObject::commonKeywords();
    keywords.insert(keywords.end(), {"fields", "probeLocations", "method", "radius", "minParticles", "face", "frame"});
    return keywords;
}

PointSamplerSettings readSettings(const Dictionary& dict, const CaseLattice& lattice)
{
    PointSamplerSettings settings;
    settings.dimension = lattice.dimension;
    settings.l0 = lattice.l0;
    const scalar radius = dict.getOrDefault<scalar>("radius", 2.1);
    if (!(radius > 0)) {
        throw dict.error("radius", "expected a positive radius (in units of l0)");
    }
    settings.radius = radius * lattice.l0;
    settings.method = probeMethods().select(dict, "method", "weightedAverage");
    settings.minParticles = dict.getOrDefault<int>("minParticles", -1);
    if (dict.found("minParticles") && settings.minParticles < 1) {
        throw dict.error("minParticles", "expected at least 1");
    }
    return settings;
}

// Checks the keywords first, so a misspelt keyword is reported before what it leaves out.
std::vector<std::string> readFieldNames(const Dictionary& dict)
{
    dict.checkKeywords(probeKeywords());
    auto fields = dict.get<std::vector<std::string>>("fields");
    if (fields.empty()) {
        throw dict.error("fields", "expected at least one field name");
    }
    return fields;
}

std::vector<Vector> readLocations(const Dictionary& dict, const CaseLattice& lattice)
{
    auto locations = dict.get<std::vector<Vector>>("probeLocations");
    checkLocations(dict, "probeLocations", "probe", locations, lattice);
    return locations;
}

// The `face` sub-dictionary, if any: only the wall sensor has a face.
std::optional<SensorFace> readFace(const Dictionary& dict, const PointSampler& sampler, const CaseLattice& lattice)
{
    const Dictionary* face = dict.findDict("face");
    if (!face) {
        return std::nullopt;
    }
    if (sampler.settings().method != ProbeMethod::wallSensor) {
        throw dict.error("face", "a sensor face needs method wallSensor, not " +
                                     probeMethods().nameOf(sampler.settings().method));
    }
    face->checkKeywords({"diameter", "normal"});
    const scalar diameter = face->get<scalar>("diameter");
    if (!(diameter > 0)) {
        throw face->error("diameter", "expected a positive diameter (m)");
    }
    const Vector normal = face->get<Vector>("normal");
    const bool inPlane = lattice.dimension == 3 || normal.z() == 0;
    if (!(normal.norm() > 0) || !inPlane) {
        throw face->error("normal", "expected a non-zero normal in the plane of the case");
    }
    SensorFace sensorFace(sampler.points(), diameter, normal, sampler.settings());
    checkLocations(*face, "diameter", "face point", sensorFace.points(), lattice);
    return sensorFace;
}

} // namespace

Probes::Probes(const numerics::FunctionObjectSetup& setup)
    : FunctionObject(setup),
      dict_(setup.dict),
      folder_(setup.outputFolder()),
      precision_(setup.writePrecision),
      fields_(readFieldNames(setup.dict)),
      sampler_(readLocations(setup.dict, setup.lattice), readSettings(setup.dict, setup.lattice)),
      face_(readFace(setup.dict, sampler_, setup.lattice)),
      frame_(setup.dict, setup.simulationCase),
      reference_(sampler_.points())
{
    if (face_ && frame_.moves()) {
        throw setup.dict.error("face", "a sensor face does not move with a body; leave out `face` or `frame`");
    }
}

std::vector<std::string> Probes::headerNotes() const
{
    const auto& settings = sampler_.settings();
    std::vector<std::string> notes{"Method " + probeMethods().nameOf(settings.method) + ", radius " +
                                   formatValue(settings.radius, precision_) + " m: nan where fewer than " +
                                   std::to_string(sampler_.minParticles()) +
                                   " fluid particles lie within the radius"};
    if (frame_.moves()) {
        notes.push_back(frame_.note());
    }
    return notes;
}

void Probes::openFiles(const ParticleFields& particles)
{
    for (const auto& field : fields_) {
        if (!particles.has(field)) {
            auto names = particles.names();
            names.erase(std::remove(names.begin(), names.end(), "position"), names.end());
            std::string available;
            for (const auto& known : names) {
                available += " " + known;
            }
            throw dict_.error("fields", "unknown field '" + field + "'; the particles have:" + available);
        }
        const FieldKind kind = particles.kind(field);
        if (kind != FieldKind::scalar && kind != FieldKind::vector) {
            throw dict_.error("fields", "field '" + field + "' is a " + kindName(kind) +
                                            " field; probes sample scalar and vector fields");
        }
    }
    for (std::size_t f = 0; f < fields_.size(); ++f) {
        files_.push_back(std::make_unique<SampleFile>(
            SampleFile::perLocation(folder_ / fields_[f], "Probe", sampler_.points(), precision_, headerNotes())));
        if (!face_) {
            continue;
        }
        if (particles.kind(fields_[f]) != FieldKind::scalar) {
            throw dict_.error("face", "a sensor face averages scalar fields (the pressure); '" + fields_[f] +
                                          "' is a " + kindName(particles.kind(fields_[f])) + " field");
        }
        const std::string note = "Mean over a face of diameter " + formatValue(face_->diameter(), precision_) +
                                 " m (" + std::to_string(face_->pointsPerFace()) +
                                 " points, dry ones as 0): nan where the whole face is dry";
        faceFiles_.push_back(std::make_unique<SampleFile>(SampleFile::perLocation(
            folder_ / (fields_[f] + "Face"), "Probe", sampler_.points(), precision_, {note})));
    }
}

void Probes::sample(const numerics::ParticleState& state)
{
    const ParticleFields& particles = state.particles;
    if (files_.empty()) {
        openFiles(particles);
    }
    if (frame_.moves()) {
        sampler_.moveTo(frame_.place(reference_, state));
    }
    sampler_.locate(particles);
    const int precision = precision_;
    for (std::size_t f = 0; f < fields_.size(); ++f) {
        std::vector<std::string> values;
        if (particles.kind(fields_[f]) == FieldKind::scalar) {
            for (const scalar value : sampler_.sample(particles.get<scalar>(fields_[f]))) {
                values.push_back(formatValue(value, precision));
            }
        } else {
            for (const Vector& value : sampler_.sample(particles.get<Vector>(fields_[f]))) {
                values.push_back(formatValue(value, precision));
            }
        }
        files_[f]->writeRow(state.time, values);
    }
    if (face_) {
        face_->locate(particles);
        for (std::size_t f = 0; f < fields_.size(); ++f) {
            faceFiles_[f]->writeRow(state.time, face_->sample(particles.get<scalar>(fields_[f])));
        }
    }
}

} // namespace mps::post
