#include "VtkTestSupport.hpp"

#include "core/Dictionary.hpp"

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <sys/wait.h>

namespace mps::test {

ParticleFields sampleParticles(std::size_t count, int seed)
{
    ParticleFields particles(count);
    auto& nd = particles.add<scalar>("nd");
    auto& surface = particles.add<label>("surface");
    for (std::size_t i = 0; i < count; ++i) {
        const double s = static_cast<double>(i) + 0.1 * seed;
        particles.position()[i] = Vector(s / 3.0, std::sqrt(2.0) * s, 0.0);
        particles.U()[i] = Vector(std::sin(s), -std::cos(s) / 7.0, 0.0);
        particles.p()[i] = 1000.0 * std::exp(-s / 11.0) + seed;
        particles.type()[i] = static_cast<label>(i % 3); // fluid, wall, dummy in turn
        nd[i] = 6.5397 + s / 13.0;
        surface[i] = static_cast<label>(i * 7 + static_cast<std::size_t>(seed)) % 5 - 2;
    }
    return particles;
}

TemporaryCase::TemporaryCase(const std::string& caseName)
{
    std::string pattern = (std::filesystem::temp_directory_path() / "mps-vtk-XXXXXX").string();
    REQUIRE(mkdtemp(pattern.data()) != nullptr);
    base_ = pattern;
    root_ = base_ / caseName;
    std::filesystem::create_directories(root_ / "system");
}

TemporaryCase::~TemporaryCase()
{
    std::error_code ignored;
    std::filesystem::remove_all(base_, ignored);
}

void TemporaryCase::writeTime(const std::string& timeName, const ParticleFields& particles,
                              WriteFormat format, label index) const
{
    Dictionary uniform("time");
    if (index >= 0) {
        uniform.set("value", std::stod(timeName));
        uniform.set("name", timeName);
        uniform.set("index", index);
    }
    writeTimeFolder(simulationCase(), timeName, particles, uniform, {format, 8});
}

ToolRun runMpsToVTK(const std::filesystem::path& caseRoot, const std::string& arguments)
{
    const auto log = caseRoot.parent_path() / "log.mpsToVTK";
    const std::string command = std::string(MPS_BINARY_DIR "/mpsToVTK") + " -case '" +
                                caseRoot.string() + "' " + arguments + " > '" + log.string() +
                                "' 2>&1";
    const int status = std::system(command.c_str());
    ToolRun run;
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.output = readText(log);
    return run;
}

vtkSmartPointer<vtkUnstructuredGrid> readVtu(const std::filesystem::path& file)
{
    auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    REQUIRE(reader->GetErrorCode() == 0);
    vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
    REQUIRE(grid != nullptr);
    return grid;
}

std::string readText(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

ListedTimes seriesEntries(const std::filesystem::path& seriesFile)
{
    boost::property_tree::ptree series;
    boost::property_tree::read_json(seriesFile.string(), series);
    REQUIRE(series.get<std::string>("file-series-version") == "1.0");
    ListedTimes listed;
    for (const auto& [key, item] : series.get_child("files")) {
        listed.emplace_back(item.get<std::string>("name"),
                            std::stod(item.get<std::string>("time")));
    }
    return listed;
}

ListedTimes pvdEntries(const std::filesystem::path& pvdFile)
{
    boost::property_tree::ptree pvd;
    boost::property_tree::read_xml(pvdFile.string(), pvd);
    REQUIRE(pvd.get<std::string>("VTKFile.<xmlattr>.type") == "Collection");
    ListedTimes listed;
    for (const auto& [key, item] : pvd.get_child("VTKFile.Collection")) {
        REQUIRE(key == "DataSet");
        listed.emplace_back(item.get<std::string>("<xmlattr>.file"),
                            std::stod(item.get<std::string>("<xmlattr>.timestep")));
    }
    return listed;
}

std::vector<std::string> filesIn(const std::filesystem::path& folder)
{
    std::vector<std::string> names;
    if (std::filesystem::is_directory(folder)) {
        for (const auto& item : std::filesystem::directory_iterator(folder)) {
            names.push_back(item.path().filename().string());
        }
    }
    std::ranges::sort(names);
    return names;
}

} // namespace mps::test

namespace mps::test {

namespace {

void checkClose(double actual, double expected, double relativeTolerance)
{
    if (relativeTolerance == 0) {
        CHECK(actual == expected);
    } else {
        CHECK(actual == Approx(expected).epsilon(relativeTolerance).margin(relativeTolerance));
    }
}

} // namespace

void checkGridMatches(vtkUnstructuredGrid& grid, const ParticleFields& particles,
                      const std::vector<std::string>& fields, ParticleTypeFilter filter,
                      double relativeTolerance)
{
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        // The documented rule, restated here rather than taken from the library under test.
        const bool fluid = particles.type()[i] == 0;
        if (filter == ParticleTypeFilter::all || (filter == ParticleTypeFilter::fluid) == fluid) {
            kept.push_back(i);
        }
    }
    REQUIRE(grid.GetNumberOfPoints() == static_cast<vtkIdType>(kept.size()));
    REQUIRE(grid.GetNumberOfCells() == static_cast<vtkIdType>(kept.size()));
    for (vtkIdType cell = 0; cell < grid.GetNumberOfCells(); ++cell) {
        REQUIRE(grid.GetCellType(cell) == VTK_VERTEX);
    }
    for (std::size_t k = 0; k < kept.size(); ++k) {
        double x[3];
        grid.GetPoint(static_cast<vtkIdType>(k), x);
        for (int c = 0; c < 3; ++c) {
            checkClose(x[c], particles.position()[kept[k]][c], relativeTolerance);
        }
    }

    auto* pointData = grid.GetPointData();
    REQUIRE(pointData->GetNumberOfArrays() == static_cast<int>(fields.size()));
    for (const auto& name : fields) {
        INFO("field " << name);
        vtkDataArray* array = pointData->GetArray(name.c_str());
        REQUIRE(array != nullptr);
        REQUIRE(array->GetNumberOfTuples() == static_cast<vtkIdType>(kept.size()));
        std::visit(
            [&](const auto& values) {
                using Value = typename std::decay_t<decltype(values)>::value_type;
                if constexpr (std::is_same_v<Value, Vector>) {
                    REQUIRE(array->GetNumberOfComponents() == 3);
                    REQUIRE(array->GetDataType() == VTK_DOUBLE);
                    for (std::size_t k = 0; k < kept.size(); ++k) {
                        for (int c = 0; c < 3; ++c) {
                            checkClose(array->GetComponent(static_cast<vtkIdType>(k), c),
                                       values[kept[k]][c], relativeTolerance);
                        }
                    }
                } else if constexpr (std::is_same_v<Value, label>) {
                    REQUIRE(array->GetNumberOfComponents() == 1);
                    REQUIRE(vtkDataArray::SafeDownCast(array)->GetDataTypeSize() == 8);
                    REQUIRE(array->GetDataType() != VTK_DOUBLE);
                    REQUIRE(array->GetDataType() != VTK_FLOAT);
                    for (std::size_t k = 0; k < kept.size(); ++k) {
                        CHECK(static_cast<label>(array->GetComponent(static_cast<vtkIdType>(k),
                                                                     0)) == values[kept[k]]);
                    }
                } else {
                    REQUIRE(array->GetNumberOfComponents() == 1);
                    REQUIRE(array->GetDataType() == VTK_DOUBLE);
                    for (std::size_t k = 0; k < kept.size(); ++k) {
                        checkClose(array->GetComponent(static_cast<vtkIdType>(k), 0),
                                   values[kept[k]], relativeTolerance);
                    }
                }
            },
            particles.data(name));
    }
}

} // namespace mps::test
