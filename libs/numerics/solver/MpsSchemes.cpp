#include "numerics/solver/MpsSchemes.hpp"

#include "numerics/neighbours/NeighbourSearch.hpp"

namespace mps::numerics {

namespace {

scalar positive(const Dictionary& dict, std::string_view keyword, scalar defaultValue)
{
    const scalar value = dict.getOrDefault<scalar>(keyword, defaultValue);
    if (!(value > 0)) {
        throw dict.error(keyword, "'" + std::string(keyword) + "' must be positive, not " +
                                      std::to_string(value));
    }
    return value;
}

scalar supportRadius(const Dictionary& dict, std::string_view keyword, scalar defaultValue)
{
    const scalar value = dict.getOrDefault<scalar>(keyword, defaultValue);
    if (!(value > 1)) {
        throw dict.error(keyword, "support radius '" + std::string(keyword) +
                                      "' must be greater than 1 (it is in units of l0, and "
                                      "nearest neighbours at 1 l0 must interact), not " +
                                      std::to_string(value));
    }
    return value;
}

} // namespace

MpsSchemes MpsSchemes::read(const Dictionary& dict)
{
    dict.checkKeywords({"supportRadii", "gradient", "freeSurface", "gradientCorrection", "freeSurfaceCoeffs",
                        "wallBoundary", "densityErrorCompensation", "clampNegativePressure", "pressureEquation",
                        "neighbourSearch",
                        "neighbourSearchCoeffs", "domain"});
    MpsSchemes s;
    if (const Dictionary* radii = dict.findDict("supportRadii")) {
        radii->checkKeywords({"numberDensity", "gradient", "laplacian"});
        s.radii.numberDensity = supportRadius(*radii, "numberDensity", s.radii.numberDensity);
        s.radii.gradient = supportRadius(*radii, "gradient", s.radii.gradient);
        s.radii.laplacian = supportRadius(*radii, "laplacian", s.radii.laplacian);
    }
    s.gradient = gradientSchemes().select(dict, "gradient", "hydrostaticMinimumPressure");
    s.gradientCorrection = dict.getOrDefault<bool>("gradientCorrection", s.gradientCorrection);
    s.freeSurface.scheme = freeSurfaceSchemes().select(dict, "freeSurface", "numberDensity");
    if (const Dictionary* coeffs = dict.findDict("freeSurfaceCoeffs")) {
        coeffs->checkKeywords({"beta", "circleRadius", "coverRadius", "points", "neighbours", "neighbourRadius"});
        s.freeSurface.beta = positive(*coeffs, "beta", s.freeSurface.beta);
        if (s.freeSurface.beta >= 1) {
            throw coeffs->error("beta", "beta must be below 1 (a fraction of n0), not " +
                                            std::to_string(s.freeSurface.beta));
        }
        s.freeSurface.circleRadius = positive(*coeffs, "circleRadius", s.freeSurface.circleRadius);
        if (coeffs->found("coverRadius")) {
            s.freeSurface.coverRadius = positive(*coeffs, "coverRadius", s.freeSurface.coverRadius);
        }
        s.freeSurface.points = coeffs->getOrDefault<int>("points", s.freeSurface.points);
        if (s.freeSurface.points < 8) {
            throw coeffs->error("points", "the covered circle needs at least 8 points, not " +
                                              std::to_string(s.freeSurface.points));
        }
        s.freeSurface.neighbours = coeffs->getOrDefault<scalar>("neighbours", s.freeSurface.neighbours);
        if (!(s.freeSurface.neighbours >= 0 && s.freeSurface.neighbours <= 1)) {
            throw coeffs->error("neighbours", "neighbours is a fraction of a full neighbourhood, in [0, 1] (0: no count)");
        }
        if (coeffs->found("neighbourRadius")) {
            s.freeSurface.neighbourRadius = supportRadius(*coeffs, "neighbourRadius", 0);
        }
    }
    s.wallBoundary = WallTreatment::types().select(dict, "wallBoundary", "dummyParticles");
    s.densityErrorCompensation = dict.getOrDefault<bool>("densityErrorCompensation", true);
    s.clampNegativePressure = dict.getOrDefault<bool>("clampNegativePressure", true);
    if (const Dictionary* equation = dict.findDict("pressureEquation")) {
        equation->checkKeywords({"relaxation", "compressibility", "compressibilityMeanTime", "divergenceSource"});
        s.divergenceSource = equation->getOrDefault<bool>("divergenceSource", s.divergenceSource);
        s.sourceRelaxation = equation->getOrDefault<scalar>("relaxation", s.sourceRelaxation);
        s.compressibility = equation->getOrDefault<scalar>("compressibility", s.compressibility);
        // Without the density source the divergence must drive the pressure on its own.
        const bool relaxationValid = s.sourceRelaxation <= 1 &&
                                     (s.divergenceSource ? s.sourceRelaxation >= 0 : s.sourceRelaxation > 0);
        if (!relaxationValid) {
            throw equation->error("relaxation", s.divergenceSource
                                                    ? "relaxation must lie in [0, 1]"
                                                    : "relaxation must lie in (0, 1] (0, no density "
                                                      "source, needs divergenceSource yes)");
        }
        if (s.compressibility < 0) {
            throw equation->error("compressibility", "compressibility must not be negative");
        }
        s.compressibilityMeanTime =
            equation->getOrDefault<scalar>("compressibilityMeanTime", s.compressibilityMeanTime);
        if (s.compressibilityMeanTime < 0) {
            throw equation->error("compressibilityMeanTime",
                                  "compressibilityMeanTime must not be negative (0: the term acts on p itself)");
        }
        if (equation->found("compressibilityMeanTime") && s.compressibilityMeanTime > 0 && s.compressibility == 0) {
            throw equation->error("compressibilityMeanTime",
                                  "compressibilityMeanTime needs a positive compressibility to act on");
        }
    }

    s.neighbourSearch = NeighbourSearch::strategies().select(dict, "neighbourSearch", "smallCellVerlet");
    if (const Dictionary* coeffs = dict.findDict("neighbourSearchCoeffs")) {
        coeffs->checkKeywords({"skin"});
        s.skin = coeffs->getOrDefault<scalar>("skin", s.skin);
        if (s.skin < 0) {
            throw coeffs->error("skin", "skin must not be negative");
        }
    }
    if (const Dictionary* domain = dict.findDict("domain")) {
        s.domain = Domain::read(*domain);
    }
    return s;
}

} // namespace mps::numerics
