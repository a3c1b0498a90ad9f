#pragma once
// The value representations of the private elements FlowLens reads (internal to the module).

namespace flowlens::dicom::detail {

// Adds the private elements that vendor recognition reads (Siemens, Philips, GE) to DCMTK's data
// dictionary, with their private creators, once per process (thread-safe). An archive that stores
// a study in implicit VR little endian, the default transfer syntax of DICOM networking, drops
// every element's VR, and one that re-encodes such a file in explicit VR writes the unknown ones
// as UN. DCMTK then takes the VR from this dictionary (PS3.5 section 6.2.2: an implicit-VR
// sequence such as Siemens' per-frame (0021,xxFE) is read as items, its strings as strings), so
// such a study imports as the vendor wrote it.
void registerPrivateDictionary();

}  // namespace flowlens::dicom::detail
