#pragma once

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <png.h>

#include "render/Image.h"
#include "render/PngWriter.h"

namespace pivot::render::images {

/// Reads an RGBA PNG; false when the file is missing or unreadable.
inline bool readPng(const std::filesystem::path& file, Image& out) {
  png_image read{};
  read.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&read, file.c_str())) return false;
  read.format = PNG_FORMAT_RGBA;
  out.width = static_cast<int>(read.width);
  out.height = static_cast<int>(read.height);
  out.rgba.assign(PNG_IMAGE_SIZE(read), 0);
  return png_image_finish_read(&read, nullptr, out.rgba.data(), 0, nullptr) != 0;
}

/// How two pictures differ: like Filament's render tests, a pixel fails when a channel is off by
/// more than `maxChannel` (of 255); the pictures match when few pixels fail and the mean
/// difference stays small.
struct ImageDifference {
  bool sameSize = false;
  std::size_t failing = 0;      ///< pixels with a channel off by more than maxChannel
  double failingFraction = 0.0;
  double meanChannel = 0.0;     ///< mean absolute difference per channel, of 255
  Image diff;                   ///< black where equal, brighter where different, red if failing
};

inline ImageDifference compareImages(const Image& a, const Image& b, int maxChannel) {
  ImageDifference d;
  d.sameSize = a.width == b.width && a.height == b.height;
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

}  // namespace pivot::render::images
