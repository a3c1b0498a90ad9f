#include "DcmtkSetup.h"

#include <dcmtk/dcmdata/dcrledrg.h>
#include <dcmtk/dcmjpeg/djdecode.h>
#include <dcmtk/dcmjpls/djdecode.h>
#include <dcmtk/oflog/oflog.h>

#include <mutex>

#include "PrivateDictionary.h"

namespace flowlens::dicom::detail {

void prepareDcmtk() {
  static std::once_flag once;
  std::call_once(once, [] {
    // FlowLens reports every file it skips, and why, itself; DCMTK's own log would print a line
    // for each damaged element, without bound.
    OFLog::getLogger("dcmtk").setLogLevel(OFLogger::OFF_LOG_LEVEL);
    DJDecoderRegistration::registerCodecs();
    DJLSDecoderRegistration::registerCodecs();
    DcmRLEDecoderRegistration::registerCodecs();
    registerPrivateDictionary();
  });
}

bool canDecode(E_TransferSyntax xfer) {
  const DcmXfer x(xfer);
  if (!x.isEncapsulated()) return true;
  switch (xfer) {
    case EXS_JPEGProcess1:
    case EXS_JPEGProcess2_4:
    case EXS_JPEGProcess14:
    case EXS_JPEGProcess14SV1:
    case EXS_JPEGLSLossless:
    case EXS_JPEGLSLossy:
    case EXS_RLELossless:
    case EXS_JPEG2000LosslessOnly:  // through OpenJPEG (Jpeg2000.h)
    case EXS_JPEG2000:
      return true;
    default:
      return false;
  }
}

}  // namespace flowlens::dicom::detail
