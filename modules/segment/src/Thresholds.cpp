#include <algorithm>
#include <cmath>
#include <vector>

#include "flowlens/core/Error.h"
#include "flowlens/segment/VesselSegmentation.h"

namespace flowlens::segment {

double threshold(const FloatVolume& values, ThresholdMethod method, double parameter) {
  if (values.empty()) throw InputError("threshold of an empty volume");
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double minimum = *lo, maximum = *hi;
  switch (method) {
    case ThresholdMethod::AboveNoise:
      throw std::logic_error(
          "the AboveNoise threshold needs the study's noise level: use segmentVessels");
    case ThresholdMethod::FractionOfMax:
      if (!(parameter > 0.0 && parameter < 1.0))
        throw InputError("threshold fraction must be in (0, 1)");
      return parameter * maximum;
    case ThresholdMethod::Percentile: {
      if (!(parameter >= 0.0 && parameter <= 100.0))
        throw InputError("percentile must be 0 to 100");
      std::vector<float> sorted(values.begin(), values.end());
      const auto k =
          static_cast<std::ptrdiff_t>(parameter / 100.0 * static_cast<double>(sorted.size() - 1));
      std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
      return sorted[static_cast<std::size_t>(k)];
    }
    case ThresholdMethod::Otsu: {
      // Maximise the between-class variance over a 256-bin histogram.
      constexpr int kBins = 256;
      if (maximum <= minimum) return maximum;
      std::vector<double> histogram(kBins, 0.0);
      const double width = (maximum - minimum) / kBins;
      for (float v : values)
        histogram[std::min(kBins - 1, static_cast<int>((v - minimum) / width))] += 1.0;
      const double total = static_cast<double>(values.size());
      double sumAll = 0.0;
      for (int b = 0; b < kBins; ++b) sumAll += b * histogram[b];
      double weightLow = 0.0, sumLow = 0.0, best = -1.0;
      int bestBin = 0;
      for (int b = 0; b < kBins; ++b) {
        weightLow += histogram[b];
        sumLow += b * histogram[b];
        const double weightHigh = total - weightLow;
        if (weightLow == 0.0 || weightHigh == 0.0) continue;
        const double meanLow = sumLow / weightLow, meanHigh = (sumAll - sumLow) / weightHigh;
        const double between = weightLow * weightHigh * (meanLow - meanHigh) * (meanLow - meanHigh);
        if (between > best) {
          best = between;
          bestBin = b;
        }
      }
      return minimum + (bestBin + 1) * width;
    }
  }
  return maximum;
}

}  // namespace flowlens::segment
