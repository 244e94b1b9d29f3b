#pragma once
/// \file
/// Golden-image comparison with the tolerance of our regression tests: every channel may differ by
/// a little (rasteriser round-off) on almost every pixel, and by a bounded amount everywhere.

#include <cstddef>
#include <string>

#include "conga/render/image.hpp"

namespace conga::render {

/// Pass when at most `max_fraction_over` of the pixels have a channel differing by more than
/// `per_channel`, and no channel anywhere differs by more than `max_channel_difference`.
struct ImageTolerance {
  int per_channel = 2;
  double max_fraction_over = 0.001;  ///< 0.1 % of the pixels
  int max_channel_difference = 32;
};

struct ImageComparison {
  bool passed = false;
  int max_difference = 0;       ///< largest |Δ| over all pixels and channels (0..255)
  std::size_t pixels_over = 0;  ///< pixels with some channel |Δ| > per_channel
  std::size_t pixel_count = 0;
  std::string message;  ///< one line: verdict and the figures above
  /// Visualisation: the expected image faded to grey, pixels over `per_channel` in yellow and
  /// pixels over `max_channel_difference` in red. Empty when the sizes differ.
  Image diff;
};

/// Compares two images channel by channel (alpha included). Images of different sizes fail with a
/// message giving both sizes.
[[nodiscard]] ImageComparison compare_images(const Image& actual,
                                             const Image& expected,
                                             const ImageTolerance& tolerance = {});

}  // namespace conga::render
