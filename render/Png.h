#pragma once

#include <filesystem>

#include "Image.h"
#include "Status.h"

namespace pivot::render {

/// Writes an RGBA8 PNG, the image's row 0 at the top. Atomic: a temporary file beside `file`
/// is renamed over it, so a failure never leaves half a picture.
Status writePng(const Image& image, const std::filesystem::path& file);

/// Reads a PNG as RGBA8.
Status readPng(const std::filesystem::path& file, Image& out);

}  // namespace pivot::render
