// Cases with a mistake fail at once with exit code 1 and a message that names the problem.

#include "TankCase.hpp"

#include <catch2/catch.hpp>

using namespace mps;

namespace {

test::TankSpec smallTank()
{
    test::TankSpec spec;
    spec.tankColumns = 6;
    spec.tankRows = 6;
    spec.fluidColumns = 4;
    spec.fluidRows = 4;
    return spec;
}

// Lets `spoil` break the case files, writes the case, runs mpsSolve and checks exit code and message.
template <class Spoil>
void expectFailure(const std::string& name, Spoil spoil, const std::string& message,
                   const test::TankSpec& spec = smallTank())
{
    const auto root = test::scratchCase("bad-" + name);
    test::CaseFiles files(spec);
    files.text["system/controlDict"] += "endTime 0.002;\n";
    spoil(files);
    files.write(root, test::makeTank(spec));
    const auto run = test::runTool("mpsSolve", root);
    INFO(run.log);
    CHECK(run.exitCode == 1);
    CHECK(run.log.find("FATAL ERROR") != std::string::npos);
    CHECK(run.log.find(message) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(root / "0.002"));
    std::filesystem::remove_all(root);
}

} // namespace

TEST_CASE("a support radius below l0 is rejected", "[solver][bad]")
{
    expectFailure("radius", [](test::CaseFiles& f) {
        f.text["system/mpsSchemes"] += "supportRadii { numberDensity 0.8; }\n";
    }, "must be greater than 1");
}

TEST_CASE("an unknown model name lists the valid models", "[solver][bad]")
{
    expectFailure("model", [](test::CaseFiles& f) {
        f.text["constant/mpsModels"] = "models (gravity surfaceTension);\n";
    }, "unknown model 'surfaceTension'; valid names: collision frameAcceleration gravity laminarViscosity rigidBodies shifting");
}

TEST_CASE("an unknown pressure solver lists the valid solvers", "[solver][bad]")
{
    expectFailure("solver", [](test::CaseFiles& f) {
        f.text["system/mpsSolution"] = "pressure { solver GMRES; }\n";
    }, std::string("unknown pressure solver 'GMRES'; valid names: BiCGSTAB CHOLMOD KLU PCG ") +
#ifdef MPS_HAVE_PETSC
           "PETSc " +
#endif
           "UMFPACK");
}

TEST_CASE("CHOLMOD and PCG are refused for the non-symmetric Neumann wall matrix", "[solver][bad]")
{
    for (const std::string solver : {"CHOLMOD", "PCG"}) {
        expectFailure("symmetric" + solver, [&](test::CaseFiles& f) {
            f.text["system/mpsSolution"] = "pressure { solver " + solver + "; }\n";
            f.text["system/mpsSchemes"] += "wallBoundary neumann;\n";
        }, "keyword 'solver' in dictionary 'mpsSolution.pressure': pressure solver " + solver +
               (solver == "PCG" ? " (twoLevel)" : "") + " needs a symmetric matrix");
    }
}

TEST_CASE("an unknown face of the domain is named with the valid ones", "[solver][bad][outflow]")
{
    expectFailure("domainFace", [](test::CaseFiles& f) {
        f.text["system/mpsSchemes"] += "domain { min (-0.1 -0.1 0); max (0.2 0.2 0); open (top); }\n";
    }, "keyword 'open' in dictionary 'mpsSchemes.domain': unknown domain face 'top'; valid names: xMax xMin yMax yMin "
       "zMax zMin");
}

TEST_CASE("a domain that leaves out fluid of the start is refused", "[solver][bad][outflow][3D]")
{
    // A 2D domain (z from 0 to 0) in a 3D case: every fluid particle lies outside it.
    auto spec = smallTank();
    spec.tankDepth = 4;
    expectFailure("domain3D", [](test::CaseFiles& f) {
        f.text["system/mpsSchemes"] += "domain { min (-0.2 -0.2 0); max (1 1 0); }\n";
    }, "keyword 'max' in dictionary 'mpsSchemes.domain': the domain (-0.2 -0.2 0) to (1 1 0) leaves out fluid "
       "particle", spec);
}

TEST_CASE("the free surface's neighbour count is a fraction", "[solver][bad]")
{
    expectFailure("neighbourCount", [](test::CaseFiles& f) {
        f.text["system/mpsSchemes"] += "freeSurfaceCoeffs { neighbours 1.1; }\n";
    }, "keyword 'neighbours' in dictionary 'mpsSchemes.freeSurfaceCoeffs': neighbours is a fraction of a full "
       "neighbourhood, in [0, 1] (0: no count)");
}

TEST_CASE("the pressure equation needs a source", "[solver][bad]")
{
    expectFailure("noSource", [](test::CaseFiles& f) {
        f.text["system/mpsSchemes"] += "pressureEquation { relaxation 0; divergenceSource no; }\n";
    }, "relaxation must lie in (0, 1] (0, no density source, needs divergenceSource yes)");
    expectFailure("compressibility", [](test::CaseFiles& f) {
        f.text["system/mpsSchemes"] += "pressureEquation { compressibility -1e-9; }\n";
    }, "compressibility must not be negative");
    expectFailure("meanTime", [](test::CaseFiles& f) {
        f.text["system/mpsSchemes"] += "pressureEquation { compressibilityMeanTime -0.1; }\n";
    }, "keyword 'compressibilityMeanTime' in dictionary 'mpsSchemes.pressureEquation': compressibilityMeanTime "
       "must not be negative (0: the term acts on p itself)");
    expectFailure("meanWithoutTerm", [](test::CaseFiles& f) {
        f.text["system/mpsSchemes"] += "pressureEquation { compressibility 0; compressibilityMeanTime 0.1; }\n";
    }, "compressibilityMeanTime needs a positive compressibility to act on");
}

TEST_CASE("maxDeltaT must be positive", "[solver][bad]")
{
    expectFailure("maxDeltaT", [](test::CaseFiles& f) {
        f.text["system/controlDict"] += "maxDeltaT 0;\n";
    }, "maxDeltaT");
}

TEST_CASE("runaway limits must be positive", "[solver][bad]")
{
    expectFailure("runawaySpeed", [](test::CaseFiles& f) {
        f.text["system/mpsSolution"] += "runaway { maxSpeed -1; }\n";
    }, "maxSpeed must be positive");
    expectFailure("runawayLost", [](test::CaseFiles& f) {
        f.text["system/mpsSolution"] += "runaway { maxLostFraction 2; }\n";
    }, "maxLostFraction must lie in (0, 1]");
}

TEST_CASE("a missing field of the start time is named", "[solver][bad]")
{
    const auto root = test::scratchCase("bad-missingU");
    test::CaseFiles files(smallTank());
    files.write(root, test::makeTank(smallTank()));
    std::filesystem::remove(root / "0" / "U");
    const auto run = test::runTool("mpsSolve", root);
    INFO(run.log);
    CHECK(run.exitCode == 1);
    CHECK(run.log.find("FATAL ERROR") != std::string::npos);
    CHECK(run.log.find("U") != std::string::npos);
    std::filesystem::remove_all(root);
}

TEST_CASE("fields of different lengths are rejected", "[solver][bad]")
{
    const auto root = test::scratchCase("bad-lengths");
    test::CaseFiles files(smallTank());
    ParticleFields fields = test::makeTank(smallTank());
    files.write(root, fields);
    fields.resize(fields.size() - 1);
    writeFieldFile(root / "0" / "p", "p", fields.data("p"), WriteFormat::ascii, 6);
    const auto run = test::runTool("mpsSolve", root);
    INFO(run.log);
    CHECK(run.exitCode == 1);
    CHECK(run.log.find("FATAL ERROR") != std::string::npos);
    CHECK(run.log.find("p") != std::string::npos);
    std::filesystem::remove_all(root);
}

TEST_CASE("a case without laminarViscosity never constructs it", "[solver][models]")
{
    const auto root = test::scratchCase("noViscosity");
    test::CaseFiles files(smallTank());
    files.text["system/controlDict"] += "endTime 0.002;\n";
    files.write(root, test::makeTank(smallTank()));  // physicalProperties has no nu
    auto run = test::runTool("mpsSolve", root);
    INFO(run.log);
    CHECK(run.exitCode == 0);
    CHECK(run.log.find("Inactive models (not constructed): frameAcceleration laminarViscosity") !=
          std::string::npos);

    // Listing it constructs it, which then needs nu.
    std::filesystem::remove_all(root);
    files.text["constant/mpsModels"] = "models (gravity laminarViscosity);\n";
    files.write(root, test::makeTank(smallTank()));
    run = test::runTool("mpsSolve", root);
    CHECK(run.exitCode == 1);
    CHECK(run.log.find("nu") != std::string::npos);
    std::filesystem::remove_all(root);
}
