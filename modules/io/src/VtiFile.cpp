#include "flowlens/io/VtiFile.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSignedCharArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

#include <algorithm>

#include "RawAppendedVti.h"
#include "flowlens/core/AtomicOutput.h"
#include "flowlens/core/Error.h"

namespace flowlens::io {

const std::vector<std::vector<float>>& VtiContents::array(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw InputError("no array '" + name + "' in .vti file");
  }
  return arrays[static_cast<std::size_t>(it - names.begin())];
}

void writeVti(const std::filesystem::path& file, const VolumeGeometry& geometry,
              const std::vector<VolumeArray>& arrays) {
  vtkNew<vtkImageData> image;
  image->SetDimensions(geometry.size[0], geometry.size[1], geometry.size[2]);
  image->SetSpacing(geometry.spacingMm.data());
  image->SetOrigin(geometry.originLps.data());
  double direction[9];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      direction[3 * r + c] = geometry.direction(r, c);
    }
  }
  image->SetDirectionMatrix(direction);
  const std::size_t n = geometry.voxelCount();
  // Scratch for interleaving vector arrays, kept per thread and reused across files: fresh
  // buffers of this size come from mmap and cost a page fault per 4 KiB on every call.
  thread_local std::vector<std::vector<float>> scratch;
  if (scratch.size() < arrays.size()) scratch.resize(arrays.size());
  for (std::size_t index = 0; index < arrays.size(); ++index) {
    const VolumeArray& a = arrays[index];
    if (!a.floatComponents.empty()) {
      vtkNew<vtkFloatArray> data;
      data->SetName(a.name.c_str());
      const int components = static_cast<int>(a.floatComponents.size());
      data->SetNumberOfComponents(components);
      for (const auto& component : a.floatComponents) {
        if (component.size() != n) {
          throw std::logic_error("writeVti: array " + a.name + " has the wrong size");
        }
      }
      if (components == 1) {
        // VTK only reads it: hand over the caller's memory without a copy (save = 1: not ours
        // to free).
        data->SetArray(const_cast<float*>(a.floatComponents[0].data()), static_cast<vtkIdType>(n),
                       1);
      } else {
        std::vector<float>& buffer = scratch[index];
        buffer.resize(n * components);
        for (int c = 0; c < components; ++c) {
          const float* in = a.floatComponents[c].data();
          for (std::size_t v = 0; v < n; ++v) buffer[v * components + c] = in[v];
        }
        data->SetArray(buffer.data(), static_cast<vtkIdType>(n * components), 1);
      }
      image->GetPointData()->AddArray(data);
    } else if (!a.int8Components.empty()) {
      const int components = static_cast<int>(a.int8Components.size());
      vtkNew<vtkSignedCharArray> data;
      data->SetName(a.name.c_str());
      data->SetNumberOfComponents(components);
      data->SetNumberOfTuples(static_cast<vtkIdType>(n));
      signed char* out = data->GetPointer(0);
      for (int c = 0; c < components; ++c) {
        if (a.int8Components[c].size() != n) {
          throw std::logic_error("writeVti: array " + a.name + " has the wrong size");
        }
        for (std::size_t v = 0; v < n; ++v) out[v * components + c] = a.int8Components[c][v];
      }
      image->GetPointData()->AddArray(data);
    } else {
      if (a.byteValues.size() != n) {
        throw std::logic_error("writeVti: array " + a.name + " has the wrong size");
      }
      vtkNew<vtkUnsignedCharArray> data;
      data->SetName(a.name.c_str());
      data->SetArray(const_cast<std::uint8_t*>(a.byteValues.data()), static_cast<vtkIdType>(n), 1);
      image->GetPointData()->AddArray(data);
    }
  }
  writeFileAtomically(file, [&](const std::filesystem::path& temp) {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetFileName(temp.c_str());
    writer->SetInputData(image);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();  // raw binary: fast, and ParaView reads it
    writer->SetCompressorTypeToNone();
    if (writer->Write() != 1) {
      throw InputError("cannot write " + file.string());
    }
  });
}

VtiContents readVti(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError("no such .vti file: " + file.string());
  }
  if (auto ours = detail::readRawAppendedVti(file)) return std::move(*ours);
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || image == nullptr || image->GetNumberOfPoints() == 0) {
    throw InputError("cannot read .vti file " + file.string());
  }
  VtiContents out;
  int dims[3];
  image->GetDimensions(dims);
  out.geometry.size = {dims[0], dims[1], dims[2]};
  out.geometry.spacingMm = Eigen::Vector3d(image->GetSpacing());
  out.geometry.originLps = Eigen::Vector3d(image->GetOrigin());
  vtkMatrix3x3* d = image->GetDirectionMatrix();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      out.geometry.direction(r, c) = d->GetElement(r, c);
    }
  }
  vtkPointData* pd = image->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
    vtkDataArray* data = pd->GetArray(a);
    if (data == nullptr) {
      continue;
    }
    const int components = data->GetNumberOfComponents();
    const vtkIdType tuples = data->GetNumberOfTuples();
    std::vector<std::vector<float>> planes(components, std::vector<float>(tuples));
    if (auto* floats = vtkFloatArray::SafeDownCast(data)) {
      // The common case, without a virtual call per value.
      const float* in = floats->GetPointer(0);
      for (vtkIdType t = 0; t < tuples; ++t) {
        for (int c = 0; c < components; ++c) planes[c][t] = in[t * components + c];
      }
    } else {
      for (vtkIdType t = 0; t < tuples; ++t) {
        for (int c = 0; c < components; ++c) {
          planes[c][t] = static_cast<float>(data->GetComponent(t, c));
        }
      }
    }
    out.names.emplace_back(data->GetName() ? data->GetName() : "");
    out.arrays.push_back(std::move(planes));
  }
  return out;
}

}  // namespace flowlens::io
