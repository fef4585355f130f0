#pragma once

#include <cstddef>

#include "Image.h"

namespace pivot::render {

/// How two pictures differ, judged as Filament's render tests do: a pixel fails when a
/// channel is off by more than a tolerance; pictures match when few pixels fail and the mean
/// difference stays small.
struct ImageDifference {
  bool sameSize = false;
  std::size_t failing = 0;  ///< pixels with a channel off by more than the tolerance
  double failingFraction = 0.0;
  double meanChannel = 0.0;  ///< mean absolute difference per channel, of 255
  Image diff;                ///< black where equal, grey where close, red where failing
};

ImageDifference compareImages(const Image& a, const Image& b, int maxChannel);

/// The tolerances of golden pictures: 5/255 per channel, 0.1% of pixels, a mean of 1/255.
struct GoldenTolerance {
  int maxChannel = 5;
  double maxFailingFraction = 0.001;
  double maxMeanChannel = 1.0;
};
bool matchesGolden(const ImageDifference& d, const GoldenTolerance& t = {});

}  // namespace pivot::render
