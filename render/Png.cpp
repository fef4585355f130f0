#include "Png.h"

#include <csetjmp>
#include <string>
#include <vector>

#include <png.h>

#include "error/InputError.h"
#include "scene/AtomicFile.h"

namespace pivot::render {
namespace {

// libpng writes through this into the bytes the file gets.
void appendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void noFlush(png_structp) {}

// libpng reports errors by longjmp; this function keeps only trivially destructible locals
// between setjmp and the calls that may jump, so the jump skips no destructor.
bool encode(std::string* out, const Image& image, png_bytep* rows) {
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
  png_set_write_fn(png, out, appendBytes, noFlush);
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

  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y)
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(image.rgba.data() + static_cast<std::size_t>(y) * image.width * 4);
  std::string bytes;
  if (!encode(&bytes, image, rows.data()))
    return Status::failed(file.string() + ": cannot encode the PNG data");
  try {
    writeFileAtomically(file, bytes);
  } catch (const InputError& e) {
    return Status::failed(e.what());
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
