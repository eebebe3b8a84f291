#pragma once
// Synthetic particle layouts with known answers and small cases on disk for the post tests.

#include "core/Case.hpp"
#include "core/CaseLattice.hpp"
#include "core/ParticleFields.hpp"
#include "numerics/functionObjects/FunctionObject.hpp"

#include <filesystem>
#include <functional>
#include <string>

namespace mps::test {

inline constexpr scalar rho = 1000;
inline constexpr scalar g = 9.81;

// Adds particles of `type` at the centres ((i + 0.5) l0, (j + 0.5) l0) of the cells of
// [x0, x1] x [y0, y1] (bounds on cell edges, multiples of l0).
void addBlock(ParticleFields& particles, scalar l0, scalar x0, scalar x1, scalar y0, scalar y1,
              ParticleType type);
void addParticle(ParticleFields& particles, const Vector& x, ParticleType type);

// Still water of depth H in a tank [0, width] with three wall layers (wall then dummies)
// below the bed y = 0 and beside x = 0 and x = width; fluid pressure rho g (H - y).
ParticleFields hydrostaticTank(scalar l0, scalar width, scalar depth);

// A fresh empty folder under the system's temporary directory.
std::filesystem::path freshFolder(const std::string& name);

// A case folder with constant/lattice (the given bounds, 2D unless told) and a
// system/controlDict whose `functions` dictionary is `functions` (OpenFOAM syntax, without
// the braces).
Case writeCase(const std::filesystem::path& root, scalar l0, const Vector& boundsMin,
               const Vector& boundsMax, const std::string& functions, int dimension = 2);

// Writes a time folder with uniform/time { value; }.
void writeState(const Case& simulationCase, scalar time, const ParticleFields& particles);

std::string readText(const std::filesystem::path& file);
std::vector<std::string> readLines(const std::filesystem::path& file);

// Runs a built tool with arguments; returns its exit code, its output in `output`.
int runTool(const std::string& tool, const std::string& arguments, std::string& output);

// What a function object is built from, held for the test: a 2D case at `root` (which
// must exist) with this lattice, output under the start time `startTime`.
struct FunctionObjectInputs {
    std::string name;
    Dictionary dict;
    Case simulationCase;
    CaseLattice lattice;
    std::string startTime;

    operator numerics::FunctionObjectSetup() const { return {name, dict, simulationCase, lattice, startTime, 6}; }
};

// Samples one state at `time`, as mpsProbes does for a time folder.
inline void sample(numerics::FunctionObject& object, scalar time, const ParticleFields& particles)
{
    object.sample(numerics::ParticleState{time, 0, 0, particles});
}

} // namespace mps::test
