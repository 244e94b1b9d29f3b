#include "conga/render/image.hpp"

#include <png.h>

#include <stdexcept>
#include <string>

#include "conga/common/atomic_file.hpp"
#include "conga/render/error.hpp"

namespace conga::render {

Image::Image(int width_, int height_, std::array<std::uint8_t, 4> fill)
    : width(width_), height(height_) {
  if (width_ < 0 || height_ < 0) {
    throw std::invalid_argument("conga::render::Image: negative size " + std::to_string(width_) +
                                "x" + std::to_string(height_));
  }
  rgba.resize(4 * pixel_count());
  for (std::size_t i = 0; i < pixel_count(); ++i) {
    for (std::size_t c = 0; c < 4; ++c) rgba[4 * i + c] = fill[c];
  }
}

namespace {
std::size_t checked_offset(const Image& image, int x, int y) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) {
    throw std::out_of_range("conga::render::Image: pixel (" + std::to_string(x) + ", " +
                            std::to_string(y) + ") outside a " + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + " image");
  }
  return 4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
              static_cast<std::size_t>(x));
}
}  // namespace

std::array<std::uint8_t, 4> Image::pixel(int x, int y) const {
  const std::size_t o = checked_offset(*this, x, y);
  return {rgba[o], rgba[o + 1], rgba[o + 2], rgba[o + 3]};
}

void Image::set_pixel(int x, int y, std::array<std::uint8_t, 4> value) {
  const std::size_t o = checked_offset(*this, x, y);
  for (std::size_t c = 0; c < 4; ++c) rgba[o + c] = value[c];
}

// libpng's "simplified API" (1.6): no setjmp, errors come back in png_image::message. The PNG is
// encoded in memory and written through the atomic writer: png_image_write_to_file removes the
// path when it fails, which lost an existing picture (and unlinked a device node given as path).
void write_png(const Image& image, const std::filesystem::path& path) {
  if (image.empty() || image.rgba.size() != 4 * image.pixel_count()) {
    throw std::invalid_argument("conga::render::write_png(" + path.string() + "): image is " +
                                std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " with " + std::to_string(image.rgba.size()) + " bytes");
  }
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGBA;
  const auto stride = static_cast<png_int_32>(4 * image.width);
  const auto failed = [&](const char* what) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("conga::render::write_png: cannot " + std::string(what) + " '" +
                      path.string() + "': " + why);
  };
  png_alloc_size_t size = 0;
  if (png_image_write_to_memory(&png, nullptr, &size, 0, image.rgba.data(), stride, nullptr) == 0)
    failed("encode");
  std::string encoded(size, '\0');
  if (png_image_write_to_memory(&png, encoded.data(), &size, 0, image.rgba.data(), stride,
                                nullptr) == 0)
    failed("encode");
  encoded.resize(size);
  try {
    write_file_atomically(path.string(), encoded);
  } catch (const FileWriteError& e) {
    throw RenderError("conga::render::write_png: " + std::string(e.what()));
  }
}

Image read_png(const std::filesystem::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("conga::render::read_png: cannot read '" + path.string() + "': " + why);
  }
  // The header's size is checked before the pixels are allocated: a PNG claiming 10⁶ × 10⁶ pixels
  // would otherwise end in std::bad_alloc, and one claiming 20000² in 1.6 GB of memory.
  if (png.width == 0 || png.height == 0 || png.width > static_cast<png_uint_32>(max_image_size) ||
      png.height > static_cast<png_uint_32>(max_image_size)) {
    const std::string size = std::to_string(png.width) + "x" + std::to_string(png.height);
    png_image_free(&png);
    throw RenderError("conga::render::read_png: '" + path.string() + "' is " + size +
                      " pixels, outside [1, " + std::to_string(max_image_size) + "] per side");
  }
  png.format = PNG_FORMAT_RGBA;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (png_image_finish_read(&png, nullptr, image.rgba.data(),
                            static_cast<png_int_32>(4 * image.width), nullptr) == 0) {
    const std::string why = png.message;
    png_image_free(&png);
    throw RenderError("conga::render::read_png: cannot decode '" + path.string() + "': " + why);
  }
  return image;
}

}  // namespace conga::render
