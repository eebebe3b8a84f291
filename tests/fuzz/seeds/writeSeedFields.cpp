// Writes the field-file seeds of the fuzz corpus with the suite's own writer: each kind
// (scalar, vector, label) in ascii and binary, with the values that stress a reader
// (signed zero, subnormals, extremes, infinities, NaN, the label range).
//
// Usage: fuzzSeedFields <folder>

#include "core/FieldFile.hpp"

#include <cstdio>
#include <limits>

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s <folder>\n", argv[0]);
        return 1;
    }
    namespace fs = std::filesystem;
    using namespace mps;
    using limits = std::numeric_limits<scalar>;
    const fs::path folder = argv[1];
    fs::create_directories(folder);

    const ScalarField scalars{0.0, -0.0, 1.5, -2.25e-7, limits::denorm_min(), limits::max(), -limits::infinity(),
                              limits::quiet_NaN()};
    const VectorField vectors{Vector(0, 0, 0), Vector(0.1, -0.2, 0.3), Vector(1e300, -1e-300, 0)};
    const LabelField labels{0, 1, 2, -1, std::numeric_limits<label>::max(), std::numeric_limits<label>::min()};
    const FieldData fields[] = {scalars, vectors, labels, ScalarField{}};
    const char* names[] = {"p", "U", "type", "empty"};

    for (std::size_t i = 0; i < std::size(fields); ++i) {
        writeFieldFile(folder / (std::string(names[i]) + ".ascii"), names[i], fields[i], WriteFormat::ascii, 17);
        writeFieldFile(folder / (std::string(names[i]) + ".binary"), names[i], fields[i], WriteFormat::binary, 17);
    }
    // Fewer digits: what a case written with the default writePrecision looks like.
    writeFieldFile(folder / "U.ascii6", "U", vectors, WriteFormat::ascii, 6);
    return 0;
}
