#include "flowlens/io/PngFile.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>

#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"

namespace flowlens::io {

std::string encodePng(const PngImage& image) {
  const std::size_t row = 4 * static_cast<std::size_t>(image.width);
  if (image.width < 1 || image.height < 1 || image.rgba.size() != row * image.height)
    throw std::logic_error("encodePng: pixel data does not match the image size");
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* out = static_cast<std::uint8_t*>(data->GetScalarPointer());
  // VTK's rows run from the bottom.
  for (int y = 0; y < image.height; ++y)
    std::memcpy(out + row * static_cast<std::size_t>(image.height - 1 - y),
                image.rgba.data() + row * static_cast<std::size_t>(y), row);
  vtkNew<vtkPNGWriter> writer;
  writer->WriteToMemoryOn();
  writer->SetInputData(data);
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (writer->GetErrorCode() != 0 || bytes == nullptr || bytes->GetNumberOfValues() == 0)
    throw std::runtime_error("encodePng: VTK's PNG writer failed");
  return {reinterpret_cast<const char*>(bytes->GetPointer(0)),
          static_cast<std::size_t>(bytes->GetNumberOfValues())};
}

void writePng(const std::filesystem::path& file, const PngImage& image) {
  writeTextFileAtomically(file, encodePng(image));
}

PngImage readPng(const std::filesystem::path& file) {
  vtkNew<vtkPNGReader> reader;
  if (!std::filesystem::is_regular_file(file) || !reader->CanReadFile(file.c_str()))
    throw InputError(file.string() + " is not a readable PNG file");
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  const int components = data->GetNumberOfScalarComponents();
  if (data->GetScalarType() != VTK_UNSIGNED_CHAR || components < 1 || components > 4)
    throw InputError(file.string() + ": only 8-bit PNG images are supported");
  PngImage image{dims[0], dims[1], {}};
  image.rgba.resize(4 * static_cast<std::size_t>(dims[0]) * dims[1]);
  const auto* in = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y) {
    for (int x = 0; x < dims[0]; ++x) {
      const std::uint8_t* s =
          in + (static_cast<std::size_t>(dims[1] - 1 - y) * dims[0] + x) * components;
      std::uint8_t* d = &image.rgba[(static_cast<std::size_t>(y) * dims[0] + x) * 4];
      const bool grey = components <= 2;
      d[0] = s[0];
      d[1] = grey ? s[0] : s[1];
      d[2] = grey ? s[0] : s[2];
      d[3] = components == 4 ? s[3] : components == 2 ? s[1] : 255;
    }
  }
  return image;
}

}  // namespace flowlens::io
