#include "reports/render/image.hpp"

#include <png.h>

#include "datasets/io/atomic_file.hpp"

#include <algorithm>
#include <stdexcept>

namespace bathbench::render {

Image solid(int width, int height, Rgb color) {
  Image img;
  img.width = width;
  img.height = height;
  img.rgb.resize(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t k = 0; k < img.rgb.size(); k += 3) {
    img.rgb[k] = color.r;
    img.rgb[k + 1] = color.g;
    img.rgb[k + 2] = color.b;
  }
  return img;
}

Image hstack(const std::vector<Image>& images, Rgb background) {
  int w = 0, h = 0;
  for (const Image& i : images) {
    w += i.width;
    h = std::max(h, i.height);
  }
  Image out = solid(w, h, background);
  int x0 = 0;
  for (const Image& i : images) {
    for (int y = 0; y < i.height; ++y) {
      std::copy_n(i.rgb.data() + static_cast<std::size_t>(y) * i.width * 3, i.width * 3,
                  out.rgb.data() + (static_cast<std::size_t>(y) * w + x0) * 3);
    }
    x0 += i.width;
  }
  return out;
}

Image vstack(const std::vector<Image>& images, Rgb background) {
  int w = 0, h = 0;
  for (const Image& i : images) {
    w = std::max(w, i.width);
    h += i.height;
  }
  Image out = solid(w, h, background);
  int y0 = 0;
  for (const Image& i : images) {
    for (int y = 0; y < i.height; ++y) {
      std::copy_n(i.rgb.data() + static_cast<std::size_t>(y) * i.width * 3, i.width * 3,
                  out.rgb.data() + static_cast<std::size_t>(y0 + y) * w * 3);
    }
    y0 += i.height;
  }
  return out;
}

std::string encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument("encode_png: image size does not match its pixel buffer");
  }
  // libpng's simplified API: no time chunk, so equal pixels give equal bytes.
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  png.flags = PNG_IMAGE_FLAG_FAST;  // cheaper filter choice; pixels are unaffected
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.rgb.data(), 0, nullptr)) {
    throw std::runtime_error(std::string("encode_png: ") + png.message);
  }
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.rgb.data(), 0, nullptr)) {
    throw std::runtime_error(std::string("encode_png: ") + png.message);
  }
  bytes.resize(size);
  return bytes;
}

Image decode_png(const std::string& bytes) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size())) {
    throw std::runtime_error(std::string("decode_png: ") + png.message);
  }
  png.format = PNG_FORMAT_RGB;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    throw std::runtime_error(std::string("decode_png: ") + png.message);
  }
  return image;
}

void write_png(const std::string& path, const Image& image) {
  write_file_atomically(path, encode_png(image));
}

}  // namespace bathbench::render
