// libFuzzer target: one input = one file read as a triangle mesh and as polylines (.vtp).

#include <vtkObject.h>

#include <cstdint>

#include "FuzzInput.h"
#include "flowlens/core/Error.h"
#include "flowlens/io/VtpFile.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  vtkObject::GlobalWarningDisplayOff();  // VTK's reader errors about malformed input
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = flowlens::fuzz::writeInput(data, size, "input.vtp");
  try {
    (void)flowlens::io::readVtp(file);
  } catch (const flowlens::InputError&) {
    // Rejected input: expected. Any other exception escapes and aborts (a bug).
  }
  try {
    (void)flowlens::io::readPolylinesVtp(file);
  } catch (const flowlens::InputError&) {
  }
  return 0;
}
