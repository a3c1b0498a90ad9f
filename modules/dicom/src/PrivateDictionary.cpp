#include "PrivateDictionary.h"

#include <dcmtk/dcmdata/dcdicent.h>
#include <dcmtk/dcmdata/dcdict.h>
#include <dcmtk/dcmdata/dcvr.h>

#include <mutex>

namespace flowlens::dicom::detail {
namespace {

struct PrivateElement {
  Uint16 group;
  const char* creator;
  Uint8 elementLow;  // the element number within the creator's block (gggg,xxLL)
  DcmEVR vr;
  const char* name;
};

// Every private element that VendorRecognition.cpp reads, with the VR its vendor writes. Creators
// are matched exactly by DCMTK, so each spelling in use has its own line.
constexpr PrivateElement kReadPrivateElements[] = {
    {0x0019, "GEMS_ACQU_01", 0xCC, EVR_SS, "GeVelocityEncoding"},
    {0x0019, "GEMS_ACQU_01", 0xE2, EVR_DS, "GeVelocityEncodeScale"},
    {0x0043, "GEMS_PARM_01", 0x30, EVR_SS, "GeVasCollapseFlag"},
    {0x2001, "Philips Imaging DD 001", 0x08, EVR_IS, "PhilipsPhaseNumber"},
    {0x2001, "Philips Imaging DD 001", 0x16, EVR_SS, "PhilipsNumberOfPcDirections"},
    {0x2001, "Philips Imaging DD 001", 0x1A, EVR_FL, "PhilipsPcVelocity"},
    {0x2005, "Philips MR Imaging DD 001", 0x11, EVR_CS, "PhilipsImageTypeMr"},
    {0x2005, "Philips MR Imaging DD 005", 0x0F, EVR_SQ, "PhilipsPerFrameSequence"},
    {0x0051, "SIEMENS MR HEADER", 0x14, EVR_SH, "SiemensFlowEncodingDirectionString"},
    {0x0021, "SIEMENS MR SDS 01", 0x29, EVR_SH, "SiemensFlowEncodingDirectionString"},
    {0x0021, "SIEMENS MR SDI 02", 0x29, EVR_SH, "SiemensFlowEncodingDirectionString"},
    {0x0021, "SIEMENS MR SDI 02", 0x34, EVR_FD, "SiemensFlowVenc"},
    {0x0021, "SIEMENS MR SDI 02", 0xFE, EVR_SQ, "SiemensPerFrameSequence"},
};

}  // namespace

void registerPrivateDictionary() {
  static std::once_flag once;
  std::call_once(once, [] {
    DcmDataDictionary& dictionary = dcmDataDict.wrlock();
    for (const PrivateElement& e : kReadPrivateElements) {
      // DCMTK keys private entries by creator and the element's low byte; the block is free.
      dictionary.addEntry(new DcmDictEntry(e.group, e.elementLow, DcmVR(e.vr), e.name, 1,
                                           DcmVariableVM, "FlowLens", OFTrue, e.creator));
    }
    dcmDataDict.wrunlock();
    // Defined-length UN elements in explicit VR files then read as the dictionary's VR.
    dcmEnableUnknownVRConversion.set(OFTrue);
  });
}

}  // namespace flowlens::dicom::detail
