#pragma once
/// \file
/// An 8-bit RGBA image in memory, and PNG reading/writing through libpng.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace conga::render {

/// Largest accepted image side, pixels: of a rendered image and of a PNG read_png accepts (an
/// 8192² RGBA image is 256 MiB).
inline constexpr int max_image_size = 8192;

/// Row-major RGBA8 pixels, top row first, 4 bytes per pixel, no padding:
/// the pixel (x, y) (x to the right, y down) starts at rgba[4 * (y * width + x)].
/// Invariant: rgba.size() == 4 * width * height.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  Image() = default;
  /// A width × height image filled with one colour (opaque black by default).
  Image(int width, int height, std::array<std::uint8_t, 4> fill = {0, 0, 0, 255});

  [[nodiscard]] bool empty() const noexcept { return width == 0 || height == 0; }
  [[nodiscard]] std::size_t pixel_count() const noexcept {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  /// The pixel at column x, row y (row 0 at the top). Throws std::out_of_range outside the image.
  [[nodiscard]] std::array<std::uint8_t, 4> pixel(int x, int y) const;
  void set_pixel(int x, int y, std::array<std::uint8_t, 4> value);
};

/// Writes an 8-bit RGBA PNG: encoded in memory, then written to a temporary file beside `path`
/// and renamed into place (conga/common/atomic_file.hpp), so a failed write leaves an existing
/// file untouched. Throws RenderError with the path and the reason on failure (also when a
/// non-regular file such as a device node is in the way), std::invalid_argument for an empty or
/// inconsistent image.
void write_png(const Image& image, const std::filesystem::path& path);

/// Reads any PNG libpng understands, converted to 8-bit RGBA. Throws RenderError (with the path)
/// when the file is missing or not a PNG, or when its header claims a side outside
/// [1, max_image_size] (checked before anything is allocated).
[[nodiscard]] Image read_png(const std::filesystem::path& path);

}  // namespace conga::render
