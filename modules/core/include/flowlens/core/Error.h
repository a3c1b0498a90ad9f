#pragma once
// Error types shared by all modules. Messages name the file, series, slice or frame at fault.

#include <stdexcept>
#include <string>

namespace flowlens {

// Input that cannot be used as it is (bad DICOM, inconsistent study, bad parameters).
// The CLI maps it to exit code 1.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown from a long operation when its cancellation flag was raised.
class CancelledError : public std::runtime_error {
 public:
  CancelledError() : std::runtime_error("cancelled by the user") {}
};

}  // namespace flowlens
