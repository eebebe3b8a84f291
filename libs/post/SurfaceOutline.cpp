#include "post/SurfaceOutline.hpp"

#include "core/Error.hpp"

#include <fstream>
#include <iomanip>

namespace mps::post {

namespace {

std::ofstream openForWriting(const std::filesystem::path& file, int precision)
{
    std::error_code failure;
    std::filesystem::create_directories(file.parent_path(), failure);
    std::ofstream out(file);
    if (!out) {
        throw Error("cannot open '" + file.string() + "' for writing");
    }
    out << std::setprecision(precision);
    return out;
}

void checkWritten(const std::ofstream& out, const std::filesystem::path& file)
{
    if (!out) {
        throw Error("cannot write to '" + file.string() + "'");
    }
}

} // namespace

SurfaceOutline orderSurface(const ParticleFields& particles, const std::vector<std::uint8_t>& flags,
                            int dimension, scalar linkDistance)
{
    const auto& position = particles.position();
    std::vector<Vector> points;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (flags[i]) {
            points.push_back(position[i]);
        }
    }
    SurfaceOutline outline;
    if (dimension == 3) {
        for (const auto& point : points) {
            outline.chains.push_back({point});
        }
        return outline;
    }

    // Free-surface particles are a small fraction of all, so pairwise distances are cheap.
    const std::size_t count = points.size();
    const scalar link2 = linkDistance * linkDistance;
    std::vector<std::size_t> degree(count, 0);
    for (std::size_t a = 0; a < count; ++a) {
        for (std::size_t b = a + 1; b < count; ++b) {
            if ((points[a] - points[b]).squaredNorm() < link2) {
                ++degree[a];
                ++degree[b];
            }
        }
    }
    std::vector<bool> chained(count, false);
    std::size_t remaining = count;
    while (remaining > 0) {
        std::size_t start = count;
        for (std::size_t a = 0; a < count; ++a) {
            if (chained[a]) {
                continue;
            }
            if (start == count || degree[a] < degree[start] ||
                (degree[a] == degree[start] &&
                 (points[a].x() < points[start].x() ||
                  (points[a].x() == points[start].x() && points[a].y() < points[start].y())))) {
                start = a;
            }
        }
        std::vector<Vector> chain;
        std::size_t current = start;
        while (current != count) {
            chained[current] = true;
            --remaining;
            chain.push_back(points[current]);
            std::size_t next = count;
            scalar best = link2;
            for (std::size_t b = 0; b < count; ++b) {
                const scalar d2 = (points[b] - points[current]).squaredNorm();
                if (!chained[b] && d2 < best) {
                    best = d2;
                    next = b;
                }
            }
            current = next;
        }
        outline.chains.push_back(std::move(chain));
    }
    return outline;
}

void writeOutlineCsv(const SurfaceOutline& outline, const std::filesystem::path& file, int precision)
{
    auto out = openForWriting(file, precision);
    out << "chain,x,y,z\n";
    for (std::size_t c = 0; c < outline.chains.size(); ++c) {
        for (const auto& point : outline.chains[c]) {
            out << c << ',' << point.x() << ',' << point.y() << ',' << point.z() << '\n';
        }
    }
    checkWritten(out, file);
}

void writeOutlineVtp(const SurfaceOutline& outline, const std::filesystem::path& file, int precision)
{
    std::size_t pointCount = 0;
    std::vector<std::size_t> vertices;  // chain indices written as vertices, then as lines
    std::vector<std::size_t> lines;
    for (std::size_t c = 0; c < outline.chains.size(); ++c) {
        pointCount += outline.chains[c].size();
        (outline.chains[c].size() == 1 ? vertices : lines).push_back(c);
    }
    std::vector<std::size_t> firstPoint(outline.chains.size(), 0);
    for (std::size_t c = 1; c < outline.chains.size(); ++c) {
        firstPoint[c] = firstPoint[c - 1] + outline.chains[c - 1].size();
    }

    auto out = openForWriting(file, precision);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <PolyData>\n"
        << "    <Piece NumberOfPoints=\"" << pointCount << "\" NumberOfVerts=\"" << vertices.size()
        << "\" NumberOfLines=\"" << lines.size() << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        << "      <Points>\n"
        << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const auto& chain : outline.chains) {
        for (const auto& point : chain) {
            out << "          " << point.x() << ' ' << point.y() << ' ' << point.z() << '\n';
        }
    }
    out << "        </DataArray>\n"
        << "      </Points>\n";

    auto writeCells = [&](const char* section, const std::vector<std::size_t>& chains) {
        out << "      <" << section << ">\n"
            << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
        for (const std::size_t c : chains) {
            out << "         ";
            for (std::size_t k = 0; k < outline.chains[c].size(); ++k) {
                out << ' ' << firstPoint[c] + k;
            }
            out << '\n';
        }
        out << "        </DataArray>\n"
            << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n         ";
        std::size_t offset = 0;
        for (const std::size_t c : chains) {
            offset += outline.chains[c].size();
            out << ' ' << offset;
        }
        out << "\n        </DataArray>\n"
            << "      </" << section << ">\n";
    };
    writeCells("Verts", vertices);
    writeCells("Lines", lines);

    // VTK orders cell data as vertices first, then lines.
    out << "      <CellData Scalars=\"chain\">\n"
        << "        <DataArray type=\"Int64\" Name=\"chain\" format=\"ascii\">\n         ";
    for (const auto* group : {&vertices, &lines}) {
        for (const std::size_t c : *group) {
            out << ' ' << c;
        }
    }
    out << "\n        </DataArray>\n"
        << "      </CellData>\n"
        << "    </Piece>\n"
        << "  </PolyData>\n"
        << "</VTKFile>\n";
    checkWritten(out, file);
}

} // namespace mps::post
