#include "datasets/recorded/png16.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "datasets/io/atomic_file.hpp"

namespace bathbench {
namespace {

// libpng reports errors by longjmp; these helpers keep every C++ object with a destructor
// outside the frames it jumps across, and turn the jump into an error text.
struct PngError {
  char text[200] = "";
};

void on_error(png_structp png, png_const_charp message) {
  auto* e = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(e->text, sizeof(e->text), "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

struct Reader {
  const unsigned char* data;
  std::size_t size;
  std::size_t pos;
};

void read_bytes(png_structp png, png_bytep out, png_size_t n) {
  auto* r = static_cast<Reader*>(png_get_io_ptr(png));
  if (r->size - r->pos < n) png_error(png, "file ends early (truncated)");
  std::memcpy(out, r->data + r->pos, n);
  r->pos += n;
}

/// false with error->text set on failure.
bool decode(const std::string& bytes, DepthImage& image, PngError& error) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  if (png == nullptr) {
    std::snprintf(error.text, sizeof(error.text), "cannot initialise libpng");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  Reader reader{reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), 0};
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &reader, read_bytes);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  const int depth = png_get_bit_depth(png, info);
  const int color = png_get_color_type(png, info);
  if (depth != 16 || color != PNG_COLOR_TYPE_GRAY) {
    std::snprintf(error.text, sizeof(error.text),
                  "expected a 16-bit grayscale PNG, found %d-bit colour type %d", depth, color);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  // zlib expands at most about 1032:1; a larger claim is a corrupt header.
  if (static_cast<double>(width) * height * 2 > 1100.0 * static_cast<double>(bytes.size())) {
    std::snprintf(error.text, sizeof(error.text), "a %u x %u image cannot fit in %zu bytes", width,
                  height, bytes.size());
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_swap(png);  // PNG stores 16-bit samples big-endian
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.pixels.assign(static_cast<std::size_t>(width) * height, 0);
  for (png_uint_32 y = 0; y < height; ++y) {
    png_read_row(png, reinterpret_cast<png_bytep>(&image.pixels[std::size_t{y} * width]), nullptr);
  }
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

void append_bytes(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}

void flush_nothing(png_structp) {}

bool encode(const DepthImage& image, std::string& out, PngError& error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_error, on_warning);
  if (png == nullptr) {
    std::snprintf(error.text, sizeof(error.text), "cannot initialise libpng");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &out, append_bytes, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_swap(png);
  for (int y = 0; y < image.height; ++y) {
    png_write_row(png, reinterpret_cast<png_const_bytep>(
                           &image.pixels[static_cast<std::size_t>(y) * image.width]));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

DepthImage read_png16(const std::string& path) {
  const std::string bytes = read_file(path);
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0) {
    throw std::runtime_error(path + ": not a PNG file");
  }
  DepthImage image;
  PngError error;
  if (!decode(bytes, image, error)) throw std::runtime_error(path + ": " + error.text);
  return image;
}

void write_png16(const std::string& path, const DepthImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height) {
    throw std::invalid_argument(path + ": depth image of " + std::to_string(image.width) + " x " +
                                std::to_string(image.height) + " has " +
                                std::to_string(image.pixels.size()) + " pixels");
  }
  std::string bytes;
  PngError error;
  if (!encode(image, bytes, error)) throw std::runtime_error(path + ": " + error.text);
  write_file_atomically(path, bytes);
}

}  // namespace bathbench
