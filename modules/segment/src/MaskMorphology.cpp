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

std::vector<std::uint8_t> keepLargestComponents(const VolumeGeometry& g,
                                                const std::vector<std::uint8_t>& mask, int count) {
  auto components = itk::ConnectedComponentImageFilter<MaskImage, LabelImage>::New();
  components->SetInput(toItk(g, mask));
  components->FullyConnectedOn();  // 26-connectivity
  auto relabel =
      itk::RelabelComponentImageFilter<LabelImage, LabelImage>::New();  // by size, largest = 1
  relabel->SetInput(components->GetOutput());
  relabel->Update();
  std::vector<std::uint8_t> out(mask.size());
  const auto* labels = relabel->GetOutput()->GetBufferPointer();
  for (std::size_t v = 0; v < out.size(); ++v) {
    out[v] = labels[v] >= 1 && labels[v] <= static_cast<unsigned int>(count) ? 1 : 0;
  }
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

}  // namespace flowlens::segment::detail
