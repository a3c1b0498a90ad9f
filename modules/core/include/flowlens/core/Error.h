#pragma once
// The project's error types. Every error FlowLens throws on purpose derives from flowlens::Error,
// so that a caller (the CLI's exit codes, the GUI's error box) tells them from internal failures
// (any other std::exception). Messages name the file, series, slice, frame or option at fault.

#include <stdexcept>
#include <string>

namespace flowlens {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Input that cannot be used as it is (bad DICOM, inconsistent study, bad parameters).
// The CLI maps it to exit code 1.
class InputError : public Error {
 public:
  using Error::Error;
};

// A PACS (or another network peer) could not be reached, refused the association or a request,
// or a retrieve was only partly done. The CLI maps it to exit code 4.
class NetworkError : public Error {
 public:
  using Error::Error;
};

// Thrown from a long operation when its cancellation flag was raised.
class CancelledError : public Error {
 public:
  CancelledError() : Error("cancelled by the user") {}
};

}  // namespace flowlens
