#include "PostTestCase.hpp"

#include "core/CaseLattice.hpp"
#include "core/Dictionary.hpp"
#include "core/TimeFolder.hpp"
#include "core/TimeName.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace mps::test {

void addParticle(ParticleFields& particles, const Vector& x, ParticleType type)
{
    const std::size_t i = particles.size();
    particles.resize(i + 1);
    particles.position()[i] = x;
    particles.type()[i] = static_cast<label>(type);
}

void addBlock(ParticleFields& particles, scalar l0, scalar x0, scalar x1, scalar y0, scalar y1,
              ParticleType type)
{
    const auto columns = std::lround((x1 - x0) / l0);
    const auto rows = std::lround((y1 - y0) / l0);
    for (long i = 0; i < columns; ++i) {
        for (long j = 0; j < rows; ++j) {
            addParticle(particles, Vector(x0 + (i + 0.5) * l0, y0 + (j + 0.5) * l0, 0), type);
        }
    }
}

ParticleFields hydrostaticTank(scalar l0, scalar width, scalar depth)
{
    ParticleFields particles;
    addBlock(particles, l0, 0, width, 0, depth, ParticleType::fluid);
    const scalar layers = 3 * l0;
    addBlock(particles, l0, -layers, width + layers, -l0, 0, ParticleType::wall);
    addBlock(particles, l0, -layers, width + layers, -layers, -l0, ParticleType::dummy);
    addBlock(particles, l0, -l0, 0, 0, 2 * depth, ParticleType::wall);
    addBlock(particles, l0, -layers, -l0, 0, 2 * depth, ParticleType::dummy);
    addBlock(particles, l0, width, width + l0, 0, 2 * depth, ParticleType::wall);
    addBlock(particles, l0, width + l0, width + layers, 0, 2 * depth, ParticleType::dummy);
    for (std::size_t i = 0; i < particles.size(); ++i) {
        particles.p()[i] = rho * g * (depth - particles.position()[i].y());
    }
    return particles;
}

namespace {

std::filesystem::path scratchRoot()
{
    return std::filesystem::temp_directory_path() / ("mps-test-post-" + std::to_string(::getpid()));
}

// Removes this test program's scratch folders when it exits.
struct ScratchCleaner {
    ~ScratchCleaner()
    {
        std::error_code ignored;
        std::filesystem::remove_all(scratchRoot(), ignored);
    }
} scratchCleaner;

} // namespace

std::filesystem::path freshFolder(const std::string& name)
{
    const auto folder = scratchRoot() / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

Case writeCase(const std::filesystem::path& root, scalar l0, const Vector& boundsMin,
               const Vector& boundsMax, const std::string& functions, int dimension)
{
    std::filesystem::create_directories(root / "system");
    std::filesystem::create_directories(root / "constant");
    CaseLattice lattice;
    lattice.l0 = l0;
    lattice.dimension = dimension;
    lattice.bounds = {boundsMin, boundsMax};
    lattice.write(Case(root));
    std::ofstream(root / "system" / "controlDict")
        << "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
        << "startFrom latestTime;\nstartTime 0;\nstopAt endTime;\nendTime 1;\ndeltaT 0.001;\n"
        << "writeControl timeStep;\nwriteInterval 100;\nwriteFormat ascii;\nwritePrecision 6;\n"
        << "timeFormat general;\ntimePrecision 6;\nfunctions\n{\n" << functions << "\n}\n";
    return Case(root);
}

void writeState(const Case& simulationCase, scalar time, const ParticleFields& particles)
{
    Dictionary uniform("time");
    uniform.set("value", time);
    writeTimeFolder(simulationCase, timeName(time), particles, uniform, {WriteFormat::ascii, 12});
}

std::string readText(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> readLines(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
        lines.push_back(line);
    }
    return lines;
}

int runTool(const std::string& tool, const std::string& arguments, std::string& output)
{
    const auto log = scratchRoot() / (tool + ".log");
    std::filesystem::create_directories(log.parent_path());
    const std::string command = std::string(MPS_BINARY_DIR) + "/" + tool + " " + arguments + " > " +
                                log.string() + " 2>&1";
    const int status = std::system(command.c_str());
    output = readText(log);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace mps::test
