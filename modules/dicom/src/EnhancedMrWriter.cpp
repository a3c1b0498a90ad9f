// Enhanced MR Image (multi-frame) objects: one per series member (magnitude and three velocity
// components), with the MR functional groups the IOD requires; or as Siemens XA writes them.

#include <atomic>
#include <cmath>

#include "DicomAttributes.h"
#include "WriterCommon.h"
#include "flowlens/core/Error.h"
#include "flowlens/core/ParallelFor.h"
#include "flowlens/dicom/SiemensEncoding.h"

namespace fs = std::filesystem;

namespace flowlens::dicom::detail {
namespace {

DcmItem* newItem(DcmItem& parent, const DcmTagKey& sequence) {
  DcmItem* item = nullptr;
  if (parent.findOrCreateSequenceItem(sequence, item, -2).bad() || item == nullptr) {
    throw InputError("DICOM writer: cannot create item in " +
                     std::string(DcmTag(sequence).getTagName()));
  }
  return item;
}

void putFloat64s(DcmItem& item, const DcmTagKey& key, const Eigen::Vector3d& v) {
  const Float64 values[3] = {v[0], v[1], v[2]};
  if (item.putAndInsertFloat64Array(key, values, 3).bad()) {
    throw InputError("DICOM writer: cannot set " + std::string(DcmTag(key).getTagName()));
  }
}

void putCode(DcmItem& item, const char* value, const char* scheme, const char* meaning) {
  putString(item, DCM_CodeValue, value);
  putString(item, DCM_CodingSchemeDesignator, scheme);
  putString(item, DCM_CodeMeaning, meaning);
}

// Image description attributes that appear both at the top level and in each frame's
// MR Image Frame Type item.
void putImageDescription(DcmItem& item, bool phase) {
  putString(item, DCM_PixelPresentation, "MONOCHROME");
  putString(item, DCM_VolumetricProperties, "VOLUME");
  putString(item, DCM_VolumeBasedCalculationTechnique, "NONE");
  putString(item, DCM_ComplexImageComponent, phase ? "PHASE" : "MAGNITUDE");
  putString(item, DCM_AcquisitionContrast, "FLOW_ENCODED");
}

// Siemens XA (Numaris X) objects carry no standard MR Velocity Encoding macro: the flow code and
// FlowVENC sit only in a private per-frame sequence, and phase values are stored as in classic
// Siemens images (a fraction of VENC), not rescaled to cm/s.
bool siemensXa(const StudyContext& ctx) {
  return ctx.options.variant == StudyVariant::SiemensXaEnhanced;
}

void writeSiemensXaEncoding(DcmItem& frame, const StudyContext& ctx, int axis) {
  const auto& acq = *ctx.acquisition;
  const auto codes = siemensCodesFor(acq.geometry.direction.col(0), acq.geometry.direction.col(1));
  const double venc = acq.encoding[axis].vencCmS;
  auto* sequence =
      new DcmSequenceOfItems(reservePrivateTag(frame, 0x0021, "SIEMENS MR SDI 02", 0xFE, EVR_SQ));
  auto* item = new DcmItem();
  item->putAndInsertString(
      reservePrivateTag(*item, 0x0021, "SIEMENS MR SDI 02", 0x29, EVR_LO),
      siemensPrivateFlowCode(codes[axis], static_cast<int>(std::lround(venc))).c_str());
  item->putAndInsertFloat64(reservePrivateTag(*item, 0x0021, "SIEMENS MR SDI 02", 0x34, EVR_FD),
                            venc);
  sequence->insert(item);
  frame.insert(sequence, OFTrue);
}

void writeSharedGroups(DcmItem& shared, const StudyContext& ctx, int role) {
  const auto& acq = *ctx.acquisition;
  const auto& g = acq.geometry;
  const bool phase = role > 0;
  DcmItem* pixel = newItem(shared, DCM_PixelMeasuresSequence);
  putString(*pixel, DCM_PixelSpacing, formatDs({g.spacingMm[1], g.spacingMm[0]}));
  putString(*pixel, DCM_SliceThickness, formatDs(g.spacingMm[2]));
  putString(*pixel, DCM_SpacingBetweenSlices, formatDs(g.spacingMm[2]));
  DcmItem* orientation = newItem(shared, DCM_PlaneOrientationSequence);
  const Eigen::Vector3d row = g.direction.col(0), col = g.direction.col(1);
  putString(*orientation, DCM_ImageOrientationPatient,
            formatDs({row[0], row[1], row[2], col[0], col[1], col[2]}));

  DcmItem* timing = newItem(shared, DCM_MRTimingAndRelatedParametersSequence);
  putString(*timing, DCM_RepetitionTime, "5.2");
  putString(*timing, DCM_FlipAngle, "15");
  putString(*timing, DCM_EchoTrainLength, "1");
  putString(*timing, DCM_RFEchoTrainLength, "1");
  putString(*timing, DCM_GradientEchoTrainLength, "1");
  putString(*timing, DCM_GradientOutputType, "DB_DT");
  putString(*timing, DCM_GradientOutput, "50");
  DcmItem* sar = newItem(*timing, DCM_SpecificAbsorptionRateSequence);
  putString(*sar, DCM_SpecificAbsorptionRateDefinition, "IEC_WHOLE_BODY");
  sar->putAndInsertFloat64(DCM_SpecificAbsorptionRateValue, 0.4);
  DcmItem* mode = newItem(*timing, DCM_OperatingModeSequence);
  putString(*mode, DCM_OperatingModeType, "GRADIENT");
  putString(*mode, DCM_OperatingMode, "IEC_NORMAL");

  DcmItem* fov = newItem(shared, DCM_MRFOVGeometrySequence);
  putString(*fov, DCM_InPlanePhaseEncodingDirection, "COLUMN");
  putString(*fov, DCM_MRAcquisitionFrequencyEncodingSteps, std::to_string(g.size[0]));
  putString(*fov, DCM_MRAcquisitionPhaseEncodingStepsInPlane, std::to_string(g.size[1]));
  putString(*fov, DCM_MRAcquisitionPhaseEncodingStepsOutOfPlane, std::to_string(g.size[2]));
  putString(*fov, DCM_PercentSampling, "100");
  putString(*fov, DCM_PercentPhaseFieldOfView, "100");
  putString(*newItem(shared, DCM_MREchoSequence), DCM_EffectiveEchoTime, "2.6");

  DcmItem* modifier = newItem(shared, DCM_MRModifierSequence);
  putString(*modifier, DCM_InversionRecovery, "NO");
  putString(*modifier, DCM_FlowCompensation, "NONE");
  putString(*modifier, DCM_T2Preparation, "NO");
  putString(*modifier, DCM_SpectrallySelectedExcitation, "NONE");
  putString(*modifier, DCM_SpatialPresaturation, "NONE");
  putString(*modifier, DCM_PartialFourier, "NO");
  putString(*modifier, DCM_ParallelAcquisition, "NO");
  DcmItem* imaging = newItem(shared, DCM_MRImagingModifierSequence);
  putString(*imaging, DCM_MagnetizationTransfer, "NONE");
  putString(*imaging, DCM_BloodSignalNulling, "NO");
  putString(*imaging, DCM_Tagging, "NONE");
  putString(*imaging, DCM_TransmitterFrequency, "123.25");
  putString(*imaging, DCM_PixelBandwidth, "500");
  DcmItem* receive = newItem(shared, DCM_MRReceiveCoilSequence);
  putString(*receive, DCM_ReceiveCoilName, "BODY");
  putString(*receive, DCM_ReceiveCoilManufacturerName, "FlowLens");
  putString(*receive, DCM_ReceiveCoilType, "VOLUME");
  putString(*receive, DCM_QuadratureReceiveCoil, "YES");
  DcmItem* transmit = newItem(shared, DCM_MRTransmitCoilSequence);
  putString(*transmit, DCM_TransmitCoilName, "BODY");
  putString(*transmit, DCM_TransmitCoilManufacturerName, "FlowLens");
  putString(*transmit, DCM_TransmitCoilType, "BODY");
  putString(*newItem(shared, DCM_MRAveragesSequence), DCM_NumberOfAverages, "1");

  if (!phase && !siemensXa(ctx)) {
    // The magnitude comes from the same phase-contrast acquisition, so the IOD wants the
    // MR Velocity Encoding macro here too: one item per encoding direction.
    for (const auto& axis : acq.encoding) {
      DcmItem* encoding = newItem(shared, DCM_MRVelocityEncodingSequence);
      putFloat64s(*encoding, DCM_VelocityEncodingDirection, axis.directionLps);
      encoding->putAndInsertFloat64(DCM_VelocityEncodingMinimumValue, -axis.vencCmS);
      encoding->putAndInsertFloat64(DCM_VelocityEncodingMaximumValue, axis.vencCmS);
    }
  }
  DcmItem* anatomy = newItem(shared, DCM_FrameAnatomySequence);
  putCode(*newItem(*anatomy, DCM_AnatomicRegionSequence), "43799004", "SCT", "Thorax");
  putString(*anatomy, DCM_FrameLaterality, "U");

  if (phase && siemensXa(ctx)) {
    // v = (2 s - 4096) / 4096 VENC, as in classic Siemens phase images.
    DcmItem* transform = newItem(shared, DCM_PixelValueTransformationSequence);
    putString(*transform, DCM_RescaleIntercept, "-4096");
    putString(*transform, DCM_RescaleSlope, "2");
    putString(*transform, DCM_RescaleType, "US");
    return;
  }
  // Stored values map to cm/s (velocity) or stay as they are (magnitude).
  const double venc = phase ? acq.encoding[role - 1].vencCmS : 0.0;
  const double slope = phase ? venc / 2048.0 : 1.0;
  const double intercept = phase ? -venc : 0.0;
  DcmItem* transform = newItem(shared, DCM_PixelValueTransformationSequence);
  putString(*transform, DCM_RescaleIntercept, formatDs(intercept));
  putString(*transform, DCM_RescaleSlope, formatDs(slope));
  putString(*transform, DCM_RescaleType, phase ? "CM/S" : "US");
  if (phase) {
    DcmItem* rwv = newItem(shared, DCM_RealWorldValueMappingSequence);
    rwv->putAndInsertUint16(DCM_RealWorldValueFirstValueMapped, 0);
    rwv->putAndInsertUint16(DCM_RealWorldValueLastValueMapped, 4095);
    rwv->putAndInsertFloat64(DCM_RealWorldValueIntercept, intercept);
    rwv->putAndInsertFloat64(DCM_RealWorldValueSlope, slope);
    putString(*rwv, DCM_LUTExplanation, "velocity along the encoding direction");
    putString(*rwv, DCM_LUTLabel, "VELOCITY");
    putCode(*newItem(*rwv, DCM_MeasurementUnitsCodeSequence), "cm/s", "UCUM",
            "centimeter per second");
  }
}

void writeFrame(DcmItem& frame, const StudyContext& ctx, int role, std::size_t f, int k) {
  const auto& acq = *ctx.acquisition;
  const auto& g = acq.geometry;
  const bool phase = role > 0;
  DcmItem* content = newItem(frame, DCM_FrameContentSequence);
  putString(*content, DCM_FrameAcquisitionDateTime, ctx.date + ctx.time);
  putString(*content, DCM_FrameReferenceDateTime, ctx.date + ctx.time);
  putString(*content, DCM_FrameAcquisitionDuration, "100");
  putString(*content, DCM_StackID, "1");
  content->putAndInsertUint32(DCM_InStackPositionNumber, static_cast<Uint32>(k + 1));
  content->putAndInsertUint32(DCM_TemporalPositionIndex, static_cast<Uint32>(f + 1));
  const Uint32 indexValues[2] = {static_cast<Uint32>(k + 1), static_cast<Uint32>(f + 1)};
  content->putAndInsertUint32Array(DCM_DimensionIndexValues, indexValues, 2);

  const Eigen::Vector3d position = g.lpsFromIjk(Eigen::Vector3d(0.0, 0.0, k));
  putString(*newItem(frame, DCM_PlanePositionSequence), DCM_ImagePositionPatient,
            formatDs({position[0], position[1], position[2]}));
  DcmItem* cardiac = newItem(frame, DCM_CardiacSynchronizationSequence);
  cardiac->putAndInsertFloat64(DCM_NominalCardiacTriggerDelayTime, acq.triggerTimesMs[f]);
  cardiac->putAndInsertFloat64(DCM_ActualCardiacTriggerDelayTime, acq.triggerTimesMs[f]);
  cardiac->putAndInsertFloat64(DCM_RRIntervalTimeNominal, ctx.options.rrIntervalMs);
  DcmItem* type = newItem(frame, DCM_MRImageFrameTypeSequence);
  putString(*type, DCM_FrameType,
            phase ? "ORIGINAL\\PRIMARY\\FLOW_ENCODED\\VELOCITY"
                  : "ORIGINAL\\PRIMARY\\FLOW_ENCODED\\NONE");
  putImageDescription(*type, phase);
  if (phase && siemensXa(ctx)) {
    writeSiemensXaEncoding(frame, ctx, role - 1);
  } else if (phase) {
    const auto& axis = acq.encoding[role - 1];
    DcmItem* encoding = newItem(frame, DCM_MRVelocityEncodingSequence);
    putFloat64s(*encoding, DCM_VelocityEncodingDirection, axis.directionLps);
    encoding->putAndInsertFloat64(DCM_VelocityEncodingMinimumValue, -axis.vencCmS);
    encoding->putAndInsertFloat64(DCM_VelocityEncodingMaximumValue, axis.vencCmS);
  }
}

void writeEnhancedObject(const StudyContext& ctx, int role, const fs::path& file) {
  const auto& acq = *ctx.acquisition;
  const auto& g = acq.geometry;
  const bool phase = role > 0;
  const std::size_t frames = acq.triggerTimesMs.size();
  const std::size_t slices = static_cast<std::size_t>(g.size[2]);
  const std::size_t planeSize = static_cast<std::size_t>(g.size[0]) * g.size[1];

  DcmFileFormat format;
  DcmDataset& ds = *format.getDataset();
  writeCommonModules(ds, ctx, 0, 20, "4D flow enhanced MR", UID_EnhancedMRImageStorage);
  putString(ds, DCM_InstanceNumber, std::to_string(role + 1));
  putString(ds, DCM_ImageType,
            phase ? "ORIGINAL\\PRIMARY\\FLOW_ENCODED\\VELOCITY"
                  : "ORIGINAL\\PRIMARY\\FLOW_ENCODED\\NONE");
  putImageDescription(ds, phase);
  putString(ds, DCM_AcquisitionNumber, "1");
  putString(ds, DCM_AcquisitionDateTime, ctx.date + ctx.time);
  putString(ds, DCM_AcquisitionDuration, "600");
  putString(ds, DCM_ContentQualification, "RESEARCH");
  putString(ds, DCM_ResonantNucleus, "1H");
  putString(ds, DCM_KSpaceFiltering, "NONE");
  putString(ds, DCM_MagneticFieldStrength, "3");
  putString(ds, DCM_ApplicableSafetyStandardAgency, "IEC");
  putString(ds, DCM_BurnedInAnnotation, "NO");
  putString(ds, DCM_LossyImageCompression, "00");
  putString(ds, DCM_PresentationLUTShape, "IDENTITY");

  // MR Pulse Sequence module.
  putString(ds, DCM_PulseSequenceName, "FL3D_PC");
  putString(ds, DCM_MRAcquisitionType, "3D");
  putString(ds, DCM_EchoPulseSequence, "GRADIENT");
  putString(ds, DCM_MultiPlanarExcitation, "NO");
  putString(ds, DCM_PhaseContrast, "YES");
  if (!siemensXa(ctx)) {
    for (const auto& axis : acq.encoding)
      putFloat64s(*newItem(ds, DCM_VelocityEncodingAcquisitionSequence),
                  DCM_VelocityEncodingDirection, axis.directionLps);
  }
  putString(ds, DCM_TimeOfFlightContrast, "NO");
  putString(ds, DCM_SteadyStatePulseSequence, "NONE");
  putString(ds, DCM_EchoPlanarPulseSequence, "NO");
  putString(ds, DCM_SaturationRecovery, "NO");
  putString(ds, DCM_SpectrallySelectedSuppression, "NONE");
  putString(ds, DCM_OversamplingPhase, "NONE");
  putString(ds, DCM_GeometryOfKSpaceTraversal, "RECTILINEAR");
  putString(ds, DCM_RectilinearPhaseEncodeReordering, "LINEAR");
  putString(ds, DCM_SegmentedKSpaceTraversal, "SINGLE");
  putString(ds, DCM_CoverageOfKSpace, "FULL");
  putString(ds, DCM_NumberOfKSpaceTrajectories, "1");

  // Cardiac Synchronization module and Acquisition Context module.
  putString(ds, DCM_CardiacSynchronizationTechnique, "RETROSPECTIVE");
  putString(ds, DCM_CardiacSignalSource, "ECG");
  putString(ds, DCM_CardiacRRIntervalSpecified, formatDs(ctx.options.rrIntervalMs));
  putString(ds, DCM_CardiacBeatRejectionTechnique, "NONE");
  putString(ds, DCM_LowRRValue, formatDs(0.9 * ctx.options.rrIntervalMs));
  putString(ds, DCM_HighRRValue, formatDs(1.1 * ctx.options.rrIntervalMs));
  putString(ds, DCM_IntervalsAcquired, "600");
  putString(ds, DCM_IntervalsRejected, "0");
  ds.insertEmptyElement(DCM_AcquisitionContextSequence);

  // Multi-frame Dimension module: slice position within the stack, then time.
  const std::string& dimensionUid = ctx.dimensionOrganizationUid;
  putString(*newItem(ds, DCM_DimensionOrganizationSequence), DCM_DimensionOrganizationUID,
            dimensionUid);
  const DcmTagKey indices[2] = {DCM_InStackPositionNumber, DCM_TemporalPositionIndex};
  const char* labels[2] = {"slice position in stack", "cardiac phase"};
  for (int d = 0; d < 2; ++d) {
    DcmItem* index = newItem(ds, DCM_DimensionIndexSequence);
    index->putAndInsertTagKey(DCM_DimensionIndexPointer, indices[d]);
    index->putAndInsertTagKey(DCM_FunctionalGroupPointer, DCM_FrameContentSequence);
    putString(*index, DCM_DimensionOrganizationUID, dimensionUid);
    putString(*index, DCM_DimensionDescriptionLabel, labels[d]);
  }

  writeSharedGroups(*newItem(ds, DCM_SharedFunctionalGroupsSequence), ctx, role);
  std::vector<Uint16> stored(planeSize * frames * slices);
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t k = 0; k < slices; ++k) {
      writeFrame(*newItem(ds, DCM_PerFrameFunctionalGroupsSequence), ctx, role, f,
                 static_cast<int>(k));
      const std::size_t offset = planeSize * k;
      Uint16* out = stored.data() + planeSize * (f * slices + k);
      if (phase) {
        const double venc = acq.encoding[role - 1].vencCmS;
        const float* v = acq.encodedVelocityCmS[f][role - 1].data() + offset;
        for (std::size_t p = 0; p < planeSize; ++p)
          out[p] = clampStored(2048.0 * (v[p] / venc + 1.0), 12);
      } else {
        const float* m = acq.magnitude[f].data() + offset;
        for (std::size_t p = 0; p < planeSize; ++p) out[p] = magnitudeStored(m[p]);
      }
    }
  }
  putString(ds, DCM_NumberOfFrames, std::to_string(frames * slices));
  putUint16(ds, DCM_SamplesPerPixel, 1);
  putString(ds, DCM_PhotometricInterpretation, "MONOCHROME2");
  putUint16(ds, DCM_Rows, static_cast<Uint16>(g.size[1]));
  putUint16(ds, DCM_Columns, static_cast<Uint16>(g.size[0]));
  putUint16(ds, DCM_BitsAllocated, 16);
  putUint16(ds, DCM_BitsStored, 12);
  putUint16(ds, DCM_HighBit, 11);
  putUint16(ds, DCM_PixelRepresentation, 0);
  if (ds.putAndInsertUint16Array(DCM_PixelData, stored.data(), stored.size()).bad()) {
    throw InputError("DICOM writer: cannot store pixel data for " + file.string());
  }
  saveDataset(format, file);
}

}  // namespace

std::size_t writeEnhancedStudy(const StudyContext& ctx, const fs::path& directory,
                               const Progress& progress) {
  std::atomic<int> done{0};
  progress.report("writing DICOM", 0.0);
  parallelFor(0, 4, [&](std::size_t role) {
    static const char* kNames[4] = {"EMR_magnitude.dcm", "EMR_velocity1.dcm", "EMR_velocity2.dcm",
                                    "EMR_velocity3.dcm"};
    writeEnhancedObject(ctx, static_cast<int>(role), directory / kNames[role]);
    ++done;
  });
  progress.report("writing DICOM", 1.0);
  return static_cast<std::size_t>(done.load());
}

}  // namespace flowlens::dicom::detail
