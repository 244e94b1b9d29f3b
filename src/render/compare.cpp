#include "conga/render/compare.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace conga::render {

ImageComparison compare_images(const Image& actual,
                               const Image& expected,
                               const ImageTolerance& tolerance) {
  ImageComparison result;
  if (actual.width != expected.width || actual.height != expected.height ||
      actual.rgba.size() != expected.rgba.size()) {
    result.message = "image sizes differ: actual " + std::to_string(actual.width) + "x" +
                     std::to_string(actual.height) + ", expected " +
                     std::to_string(expected.width) + "x" + std::to_string(expected.height);
    return result;
  }
  result.pixel_count = actual.pixel_count();
  result.diff = Image(actual.width, actual.height);
  for (std::size_t i = 0; i < result.pixel_count; ++i) {
    int pixel_max = 0;
    for (std::size_t c = 0; c < 4; ++c) {
      const int d = std::abs(int{actual.rgba[4 * i + c]} - int{expected.rgba[4 * i + c]});
      pixel_max = std::max(pixel_max, d);
    }
    result.max_difference = std::max(result.max_difference, pixel_max);
    if (pixel_max > tolerance.per_channel) ++result.pixels_over;

    std::uint8_t* out = &result.diff.rgba[4 * i];
    if (pixel_max > tolerance.max_channel_difference) {
      out[0] = 255, out[1] = 0, out[2] = 0;
    } else if (pixel_max > tolerance.per_channel) {
      out[0] = 255, out[1] = 220, out[2] = 0;
    } else {
      // Faded luminance of the expected image, so the differences can be located.
      const int luminance =
          (2 * expected.rgba[4 * i] + 5 * expected.rgba[4 * i + 1] + expected.rgba[4 * i + 2]) / 8;
      const auto grey = static_cast<std::uint8_t>(128 + luminance / 4);
      out[0] = out[1] = out[2] = grey;
    }
    out[3] = 255;
  }
  const double fraction = result.pixel_count == 0 ? 0.0
                                                  : static_cast<double>(result.pixels_over) /
                                                        static_cast<double>(result.pixel_count);
  result.passed = fraction <= tolerance.max_fraction_over &&
                  result.max_difference <= tolerance.max_channel_difference;
  char line[256];
  std::snprintf(line, sizeof line,
                "%s: %zu of %zu pixels (%.4f %%, allowed %.4f %%) differ by more than %d; "
                "max channel difference %d (allowed %d)",
                result.passed ? "images match" : "images differ", result.pixels_over,
                result.pixel_count, 100.0 * fraction, 100.0 * tolerance.max_fraction_over,
                tolerance.per_channel, result.max_difference, tolerance.max_channel_difference);
  result.message = line;
  return result;
}

}  // namespace conga::render
