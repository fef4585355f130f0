#include "ImageCompare.h"

#include <algorithm>
#include <cstdlib>

namespace pivot::render {

ImageDifference compareImages(const Image& a, const Image& b, int maxChannel) {
  ImageDifference d;
  d.sameSize = a.width == b.width && a.height == b.height && a.rgba.size() == b.rgba.size();
  if (!d.sameSize) return d;
  d.diff = Image{a.width, a.height, std::vector<std::uint8_t>(a.rgba.size(), 0)};
  double sum = 0.0;
  const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
      const int delta = std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c]));
      worst = std::max(worst, delta);
      sum += delta;
    }
    const bool fails = worst > maxChannel;
    d.failing += fails;
    const auto level = static_cast<std::uint8_t>(std::min(255, worst * 8));
    d.diff.rgba[p * 4 + 0] = fails ? 255 : level;
    d.diff.rgba[p * 4 + 1] = fails ? 0 : level;
    d.diff.rgba[p * 4 + 2] = fails ? 0 : level;
    d.diff.rgba[p * 4 + 3] = 255;
  }
  d.failingFraction = pixels ? static_cast<double>(d.failing) / pixels : 0.0;
  d.meanChannel = pixels ? sum / (pixels * 4.0) : 0.0;
  return d;
}

bool matchesGolden(const ImageDifference& d, const GoldenTolerance& t) {
  return d.sameSize && d.failingFraction <= t.maxFailingFraction &&
         d.meanChannel <= t.maxMeanChannel;
}

}  // namespace pivot::render
