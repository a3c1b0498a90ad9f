#pragma once
// DCMTK set up for reading: its decoders for compressed transfer syntaxes, the private
// dictionary, its log (internal).

#include <dcmtk/dcmdata/dcxfer.h>

namespace flowlens::dicom::detail {

// Registers the JPEG, JPEG-LS and RLE decoders and the private elements FlowLens reads
// (PrivateDictionary.h), and silences DCMTK's log, once per process (thread-safe). Call before
// reading any file.
void prepareDcmtk();
// Whether pixel data in this transfer syntax can be decoded: native, deflated, JPEG, JPEG-LS and
// RLE can; JPEG 2000 and video syntaxes cannot (DCMTK has no free codec for them).
bool canDecode(E_TransferSyntax xfer);

}  // namespace flowlens::dicom::detail
