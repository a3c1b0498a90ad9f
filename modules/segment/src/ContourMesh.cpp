#include "ContourMesh.h"

#include <vtkAlgorithmOutput.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <cmath>
#include <optional>

namespace flowlens::segment::detail {
namespace {

// The value at the nearest voxel of an LPS point, or nullopt outside the grid.
std::optional<float> valueNear(const VolumeGeometry& g, const FloatVolume& values,
                               const Eigen::Vector3f& lps) {
  const Eigen::Vector3d p = g.ijkFromLps(lps.cast<double>());
  const long i = std::lround(p[0]), j = std::lround(p[1]), k = std::lround(p[2]);
  if (i < 0 || j < 0 || k < 0 || i >= g.size[0] || j >= g.size[1] || k >= g.size[2])
    return std::nullopt;
  return values[g.linearIndex(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k))];
}

}  // namespace

TriangleMesh contourAbove(const VolumeGeometry& g, const FloatVolume& values, double level,
                          const SurfaceOptions& options) {
  // Voxel-index space (spacing 1, origin 0, no direction), mapped to LPS at the end: that
  // handles oblique grids whatever the filters do with vtkImageData's direction matrix. VTK only
  // reads the values, so it borrows them without a copy.
  vtkNew<vtkImageData> image;
  image->SetDimensions(g.size[0], g.size[1], g.size[2]);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetArray(const_cast<float*>(values.data()), static_cast<vtkIdType>(values.size()), 1);
  image->GetPointData()->SetScalars(scalars);

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, level);
  contour->ComputeNormalsOff();
  contour->ComputeScalarsOff();
  // Nothing at this level (no vortex in a frame): VTK's smoothing and decimation would complain
  // on stderr about an empty input.
  contour->Update();
  if (contour->GetOutput()->GetNumberOfPoints() == 0) return {};
  vtkAlgorithmOutput* current = contour->GetOutputPort();
  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  if (options.smoothingIterations > 0) {
    smooth->SetInputConnection(current);
    smooth->SetNumberOfIterations(options.smoothingIterations);
    smooth->SetPassBand(options.passBand);
    smooth->NormalizeCoordinatesOn();
    smooth->BoundarySmoothingOff();
    current = smooth->GetOutputPort();
  }
  vtkNew<vtkQuadricDecimation> decimate;
  if (options.decimation > 0.0) {
    decimate->SetInputConnection(current);
    decimate->SetTargetReduction(options.decimation);
    current = decimate->GetOutputPort();
  }
  vtkAlgorithm* last = current->GetProducer();
  last->Update();
  vtkPolyData* poly = vtkPolyData::SafeDownCast(last->GetOutputDataObject(0));

  TriangleMesh mesh;
  if (!poly || poly->GetNumberOfPoints() == 0) return mesh;
  for (vtkIdType p = 0; p < poly->GetNumberOfPoints(); ++p) {
    double x[3];
    poly->GetPoint(p, x);
    mesh.pointsLps.push_back(g.lpsFromIjk(Eigen::Vector3d(x[0], x[1], x[2])).cast<float>());
  }
  vtkCellArray* polys = poly->GetPolys();
  polys->InitTraversal();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  while (polys->GetNextCell(count, ids)) {
    if (count == 3) {
      mesh.triangles.push_back({static_cast<std::uint32_t>(ids[0]),
                                static_cast<std::uint32_t>(ids[1]),
                                static_cast<std::uint32_t>(ids[2])});
    }
  }
  // Area-weighted normals of the LPS triangles; a vertex's normal is flipped when a step of one
  // voxel along it lands above the level, and the flip is then propagated by majority: the
  // triangles of flying edges are consistently wound, so one orientation for all is enough.
  std::vector<Eigen::Vector3f> normals(mesh.pointsLps.size(), Eigen::Vector3f::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f n = (mesh.pointsLps[t[1]] - mesh.pointsLps[t[0]])
                                  .cross(mesh.pointsLps[t[2]] - mesh.pointsLps[t[0]]);
    for (auto i : t) normals[i] += n;
  }
  const float step = static_cast<float>(g.spacingMm.minCoeff());
  long votesInward = 0, votesOutward = 0;
  for (std::size_t p = 0; p < normals.size(); ++p) {
    normals[p].normalize();
    const auto ahead = valueNear(g, values, mesh.pointsLps[p] + normals[p] * step);
    const auto behind = valueNear(g, values, mesh.pointsLps[p] - normals[p] * step);
    if (ahead && behind && (*ahead > level) != (*behind > level))
      (*ahead > level ? votesInward : votesOutward)++;
  }
  if (votesInward > votesOutward) {
    for (auto& n : normals) n = -n;
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  }
  mesh.normals = std::move(normals);
  return mesh;
}

}  // namespace flowlens::segment::detail
