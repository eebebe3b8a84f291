#include "vtk/WaterSurface.hpp"

#include "vtk/XmlFileWriting.hpp"

#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkMassProperties.h>
#include <vtkPointData.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>

namespace mps::vtk {

namespace {

constexpr scalar radiusInL0 = 2;  // the kernel's radius
constexpr int nodesPerL0 = 2;     // the grid's

scalar kernel(scalar r2, scalar radius2)
{
    const scalar q = 1 - r2 / radius2;
    return q > 0 ? q * q * q : 0;
}

// The kernel summed over a full cubic lattice of spacing l0 around one of its sites.
scalar latticeSum(scalar l0)
{
    const scalar radius = radiusInL0 * l0;
    const int reach = static_cast<int>(std::ceil(radiusInL0));
    scalar sum = 0;
    for (int i = -reach; i <= reach; ++i) {
        for (int j = -reach; j <= reach; ++j) {
            for (int k = -reach; k <= reach; ++k) {
                sum += kernel((i * i + j * j + k * k) * l0 * l0, radius * radius);
            }
        }
    }
    return sum;
}

} // namespace

vtkSmartPointer<vtkPolyData> waterSurface(std::span<const Vector> fluid, scalar l0)
{
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    if (fluid.empty()) {
        return mesh;
    }
    const scalar radius = radiusInL0 * l0;
    const scalar h = l0 / nodesPerL0;
    Vector low = fluid[0];
    Vector high = fluid[0];
    for (const Vector& x : fluid) {
        low = low.cwiseMin(x);
        high = high.cwiseMax(x);
    }
    // A layer of empty nodes all round, so that every piece of the mesh closes.
    low.array() -= radius + h;
    high.array() += radius + h;
    int size[3];
    for (int a = 0; a < 3; ++a) {
        size[a] = static_cast<int>(std::ceil((high[a] - low[a]) / h)) + 1;
    }
    std::vector<scalar> fraction(static_cast<std::size_t>(size[0]) * size[1] * size[2], 0);
    const scalar scale = 1 / latticeSum(l0);
    const int reach = static_cast<int>(std::ceil(radius / h));
    for (const Vector& x : fluid) {
        int centre[3];
        for (int a = 0; a < 3; ++a) {
            centre[a] = static_cast<int>(std::lround((x[a] - low[a]) / h));
        }
        for (int k = std::max(0, centre[2] - reach); k <= std::min(size[2] - 1, centre[2] + reach); ++k) {
            const scalar dz = low[2] + k * h - x[2];
            for (int j = std::max(0, centre[1] - reach); j <= std::min(size[1] - 1, centre[1] + reach); ++j) {
                const scalar dy = low[1] + j * h - x[1];
                for (int i = std::max(0, centre[0] - reach); i <= std::min(size[0] - 1, centre[0] + reach); ++i) {
                    const scalar dx = low[0] + i * h - x[0];
                    fraction[(static_cast<std::size_t>(k) * size[1] + j) * size[0] + i] +=
                        scale * kernel(dx * dx + dy * dy + dz * dz, radius * radius);
                }
            }
        }
    }
    auto grid = vtkSmartPointer<vtkImageData>::New();
    grid->SetDimensions(size);
    grid->SetOrigin(low[0], low[1], low[2]);
    grid->SetSpacing(h, h, h);
    auto values = vtkSmartPointer<vtkDoubleArray>::New();
    values->SetName("waterFraction");
    values->SetNumberOfValues(static_cast<vtkIdType>(fraction.size()));
    std::copy(fraction.begin(), fraction.end(), values->GetPointer(0));
    grid->GetPointData()->SetScalars(values);

    auto contour = vtkSmartPointer<vtkFlyingEdges3D>::New();
    contour->SetInputData(grid);
    contour->SetValue(0, 0.5);
    contour->ComputeNormalsOn();
    contour->ComputeScalarsOff();
    contour->Update();
    mesh->ShallowCopy(contour->GetOutput());
    return mesh;
}

WaterSurfaceSize measure(vtkPolyData* mesh)
{
    WaterSurfaceSize size;
    size.triangles = static_cast<std::size_t>(mesh->GetNumberOfPolys());
    if (size.triangles == 0) {
        return size;
    }
    auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
    triangles->SetInputData(mesh);
    auto properties = vtkSmartPointer<vtkMassProperties>::New();
    properties->SetInputConnection(triangles->GetOutputPort());
    properties->Update();
    size.area = properties->GetSurfaceArea();
    size.volume = properties->GetVolume();
    return size;
}

void writeWaterSurface(vtkPolyData* mesh, const std::filesystem::path& file)
{
    std::filesystem::create_directories(file.parent_path());
    auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    writer->SetInputData(mesh);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writeXmlFile(*writer, file);
}

} // namespace mps::vtk
