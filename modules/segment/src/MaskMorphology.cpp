// Connected components, hole filling and closing on binary masks, with ITK.

#include <itkBinaryBallStructuringElement.h>
#include <itkBinaryFillholeImageFilter.h>
#include <itkBinaryMorphologicalClosingImageFilter.h>
#include <itkConnectedComponentImageFilter.h>
#include <itkImage.h>
#include <itkImageRegionConstIterator.h>
#include <itkImageRegionIterator.h>
#include <itkRelabelComponentImageFilter.h>

#include "flowlens/segment/VesselSegmentation.h"

namespace flowlens::segment::detail {
namespace {

using MaskImage = itk::Image<unsigned char, 3>;
using LabelImage = itk::Image<unsigned int, 3>;

// The voxel grid only: these operations are topological, so spacing and direction do not
// matter (closing works in voxels).
MaskImage::Pointer toItk(const VolumeGeometry& g, const std::vector<std::uint8_t>& mask) {
  auto image = MaskImage::New();
  MaskImage::SizeType size;
  for (int a = 0; a < 3; ++a) size[a] = static_cast<itk::SizeValueType>(g.size[a]);
  image->SetRegions(MaskImage::RegionType(size));
  image->Allocate();
  std::copy(mask.begin(), mask.end(), image->GetBufferPointer());
  return image;
}

template <typename Image>
std::vector<std::uint8_t> fromItk(const Image* image, std::size_t n) {
  std::vector<std::uint8_t> out(n);
  const auto* p = image->GetBufferPointer();
  for (std::size_t v = 0; v < n; ++v) out[v] = p[v] != 0 ? 1 : 0;
  return out;
}

}  // namespace

std::vector<std::int32_t> labelComponents(const VolumeGeometry& g,
                                          const std::vector<std::uint8_t>& mask,
                                          std::size_t minVoxels, bool fullyConnected) {
  auto components = itk::ConnectedComponentImageFilter<MaskImage, LabelImage>::New();
  components->SetInput(toItk(g, mask));
  components->SetFullyConnected(fullyConnected);  // 26- or 6-connectivity
  auto relabel =
      itk::RelabelComponentImageFilter<LabelImage, LabelImage>::New();  // by size, largest = 1
  relabel->SetInput(components->GetOutput());
  relabel->SetMinimumObjectSize(minVoxels);  // smaller ones become 0
  relabel->Update();
  std::vector<std::int32_t> out(mask.size());
  const auto* labels = relabel->GetOutput()->GetBufferPointer();
  for (std::size_t v = 0; v < out.size(); ++v) out[v] = static_cast<std::int32_t>(labels[v]);
  return out;
}

std::vector<std::uint8_t> fillHoles(const VolumeGeometry& g,
                                    const std::vector<std::uint8_t>& mask) {
  auto filter = itk::BinaryFillholeImageFilter<MaskImage>::New();
  filter->SetInput(toItk(g, mask));
  filter->SetForegroundValue(1);
  filter->FullyConnectedOn();
  filter->Update();
  return fromItk(filter->GetOutput(), mask.size());
}

std::vector<std::uint8_t> close(const VolumeGeometry& g, const std::vector<std::uint8_t>& mask,
                                int radius) {
  using Ball = itk::BinaryBallStructuringElement<unsigned char, 3>;
  Ball ball;
  ball.SetRadius(static_cast<itk::SizeValueType>(radius));
  ball.CreateStructuringElement();
  auto filter = itk::BinaryMorphologicalClosingImageFilter<MaskImage, MaskImage, Ball>::New();
  filter->SetInput(toItk(g, mask));
  filter->SetKernel(ball);
  filter->SetForegroundValue(1);
  filter->Update();
  return fromItk(filter->GetOutput(), mask.size());
}

std::vector<std::uint8_t> fillSmallSliceHoles(const VolumeGeometry& g,
                                              const std::vector<std::uint8_t>& mask,
                                              double maxAreaMm2) {
  std::vector<std::uint8_t> out = mask;
  for (int normal = 0; normal < 3; ++normal) {
    const int a = (normal + 1) % 3, b = (normal + 2) % 3;  // the slice's two axes
    const int na = g.size[a], nb = g.size[b];
    const double pixelMm2 = g.spacingMm[a] * g.spacingMm[b];
    const auto index = [&](int slice, int u, int w) {
      std::array<int, 3> ijk{};
      ijk[normal] = slice;
      ijk[a] = u;
      ijk[b] = w;
      return g.linearIndex(ijk[0], ijk[1], ijk[2]);
    };
    std::vector<int> component(static_cast<std::size_t>(na) * nb);
    std::vector<std::pair<int, int>> stack, members;
    for (int slice = 0; slice < g.size[normal]; ++slice) {
      std::fill(component.begin(), component.end(), -1);
      // Background components (4-connected); one that touches the slice's edge is outside, not
      // a hole.
      for (int u0 = 0; u0 < na; ++u0)
        for (int w0 = 0; w0 < nb; ++w0) {
          const std::size_t p0 = static_cast<std::size_t>(u0) * nb + w0;
          if (mask[index(slice, u0, w0)] || component[p0] >= 0) continue;
          bool touchesEdge = false;
          members.clear();
          stack.assign(1, {u0, w0});
          component[p0] = 1;
          while (!stack.empty()) {
            const auto [u, w] = stack.back();
            stack.pop_back();
            members.push_back({u, w});
            touchesEdge = touchesEdge || u == 0 || w == 0 || u == na - 1 || w == nb - 1;
            const std::pair<int, int> next[] = {{u - 1, w}, {u + 1, w}, {u, w - 1}, {u, w + 1}};
            for (const auto& [x, y] : next) {
              if (x < 0 || y < 0 || x >= na || y >= nb) continue;
              const std::size_t q = static_cast<std::size_t>(x) * nb + y;
              if (component[q] >= 0 || mask[index(slice, x, y)]) continue;
              component[q] = 1;
              stack.push_back({x, y});
            }
          }
          if (!touchesEdge && static_cast<double>(members.size()) * pixelMm2 <= maxAreaMm2)
            for (const auto& [u, w] : members) out[index(slice, u, w)] = 1;
        }
    }
  }
  return out;
}

}  // namespace flowlens::segment::detail
