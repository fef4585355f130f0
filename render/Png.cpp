#include "Png.h"

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <system_error>
#include <vector>

#include <png.h>

namespace pivot::render {
namespace {

// libpng reports errors by longjmp; this function keeps only trivially destructible locals
// between setjmp and the calls that may jump, so the jump skips no destructor.
bool encode(std::FILE* f, const Image& image, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

Status writePng(const Image& image, const std::filesystem::path& file) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    return Status::failed(file.string() + ": cannot write an empty or inconsistent image");

  std::filesystem::path tmp = file;
  tmp += ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr)
    return Status::failed(file.string() + ": cannot write: " + std::strerror(errno));

  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y)
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(image.rgba.data() + static_cast<std::size_t>(y) * image.width * 4);
  const bool encoded = encode(f, image, rows.data());
  const bool closed = std::fclose(f) == 0;
  std::error_code ec;
  if (!encoded || !closed) {
    std::filesystem::remove(tmp, ec);
    return Status::failed(file.string() + ": cannot write the PNG data");
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    return Status::failed(file.string() + ": cannot write: " + why);
  }
  return Status::success();
}

Status readPng(const std::filesystem::path& file, Image& out) {
  png_image read{};
  read.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&read, file.c_str()))
    return Status::failed(file.string() + ": cannot read the PNG: " + read.message);
  read.format = PNG_FORMAT_RGBA;
  out.width = static_cast<int>(read.width);
  out.height = static_cast<int>(read.height);
  out.rgba.assign(PNG_IMAGE_SIZE(read), 0);
  if (!png_image_finish_read(&read, nullptr, out.rgba.data(), 0, nullptr))
    return Status::failed(file.string() + ": cannot read the PNG: " + read.message);
  return Status::success();
}

}  // namespace pivot::render
