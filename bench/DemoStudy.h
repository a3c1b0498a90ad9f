#pragma once
// The demo-size aorta phantom the benchmarks share: 192 x 144 x 26 voxels of 1.7 x 1.7 x 2.2 mm,
// sagittal, centred at LPS (4, -12, 20) mm, Siemens encoding axes.

#include "flowlens/dicom/VendorStyle.h"
#include "flowlens/phantom/MrForwardModel.h"
#include "flowlens/phantom/Phantoms.h"

namespace flowlens::bench {

inline phantom::SimulatedAcquisition demoAorta(int frames, double vencCmS, double peakCmS,
                                               double snr, int eddyOrder = -1,
                                               double eddyAmplitudeCmS = 0.0) {
  const Eigen::Vector3d centre(4.0, -12.0, 20.0);
  phantom::AcquisitionParams params;
  params.geometry = phantom::centredGrid({192, 144, 26}, {1.7, 1.7, 2.2},
                                         phantom::standardOrientation("sagittal"), centre);
  params.frames = frames;
  params.snr = snr;
  params.encoding = dicom::encodingAxesFor(dicom::VendorStyle::Siemens, params.geometry, vencCmS);
  if (eddyOrder >= 0) {
    params.background =
        phantom::EddyCurrentField::random(eddyOrder, eddyAmplitudeCmS, params.geometry, 5);
  }
  auto aorta = phantom::makePhantom("aorta", peakCmS);
  aorta->setCentre(centre);
  aorta->setBodySemiAxes(phantom::bodySemiAxesFor(params.geometry));
  return phantom::simulateAcquisition(*aorta, params);
}

}  // namespace flowlens::bench
