#include "flowlens/segment/VesselSurface.h"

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

#include <algorithm>

#include "flowlens/core/Error.h"

namespace flowlens::segment {

TriangleMesh vesselSurface(const VolumeGeometry& g, const std::vector<std::uint8_t>& mask,
                           const SurfaceOptions& options) {
  if (std::count(mask.begin(), mask.end(), 1) == 0)
    throw InputError("vessel surface of an empty mask");
  // Work in voxel-index space (spacing 1, origin 0, no direction) and map to LPS at the end:
  // that handles oblique grids whatever the filters do with vtkImageData's direction matrix.
  vtkNew<vtkImageData> image;
  image->SetDimensions(g.size[0], g.size[1], g.size[2]);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(static_cast<vtkIdType>(mask.size()));
  for (std::size_t v = 0; v < mask.size(); ++v)
    values->SetValue(static_cast<vtkIdType>(v), mask[v] ? 1.0f : 0.0f);
  image->GetPointData()->SetScalars(values);

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, 0.5);
  contour->ComputeNormalsOff();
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
  // Normals from the LPS triangles (area-weighted), oriented away from the mask's inside.
  std::vector<Eigen::Vector3f> normals(mesh.pointsLps.size(), Eigen::Vector3f::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f n = (mesh.pointsLps[t[1]] - mesh.pointsLps[t[0]])
                                  .cross(mesh.pointsLps[t[2]] - mesh.pointsLps[t[0]]);
    for (auto i : t) normals[i] += n;
  }
  for (std::size_t p = 0; p < normals.size(); ++p) {
    normals[p].normalize();
    // Flip if a step along the normal goes into the mask.
    const Eigen::Vector3d probe =
        g.ijkFromLps((mesh.pointsLps[p] + normals[p] * static_cast<float>(g.spacingMm.minCoeff()))
                         .cast<double>());
    const long i = std::lround(probe[0]), j = std::lround(probe[1]), k = std::lround(probe[2]);
    if (i >= 0 && j >= 0 && k >= 0 && i < g.size[0] && j < g.size[1] && k < g.size[2] &&
        mask[g.linearIndex(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k))]) {
      normals[p] = -normals[p];
    }
  }
  mesh.normals = std::move(normals);
  return mesh;
}

}  // namespace flowlens::segment
