#pragma once
// DCMTK's decoders for compressed transfer syntaxes (internal).

#include <dcmtk/dcmdata/dcxfer.h>

namespace flowlens::dicom::detail {

// Registers the JPEG, JPEG-LS and RLE decoders once per process (thread-safe).
void registerDcmtkCodecs();
// Whether pixel data in this transfer syntax can be decoded: native, deflated, JPEG, JPEG-LS and
// RLE can; JPEG 2000 and video syntaxes cannot (DCMTK has no free codec for them).
bool canDecode(E_TransferSyntax xfer);

}  // namespace flowlens::dicom::detail
