#include "conga/render/compare.hpp"

#include <gtest/gtest.h>

namespace conga::render {
namespace {

Image gradient(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.set_pixel(x, y,
                      {static_cast<std::uint8_t>(x % 200 + 20),
                       static_cast<std::uint8_t>(y % 200 + 20), 100, 255});
    }
  }
  return image;
}

TEST(CompareImages, IdenticalImagesPass) {
  const Image a = gradient(100, 100);
  const ImageComparison result = compare_images(a, a);
  EXPECT_TRUE(result.passed) << result.message;
  EXPECT_EQ(result.max_difference, 0);
  EXPECT_EQ(result.pixels_over, 0u);
  EXPECT_EQ(result.pixel_count, 10000u);
  EXPECT_EQ(result.diff.width, 100);
}

TEST(CompareImages, SmallDifferencesEverywherePass) {
  const Image a = gradient(100, 100);
  Image b = a;
  for (std::size_t i = 0; i < b.rgba.size(); i += 4) b.rgba[i] += 2;  // red +2 everywhere
  EXPECT_TRUE(compare_images(b, a).passed);
  b.rgba[1] += 1;  // one channel now differs by 3... on green, which was unchanged: |Δ| = 1
  EXPECT_TRUE(compare_images(b, a).passed);
}

TEST(CompareImages, TheFractionOverTheTightBoundIsCapped) {
  const Image a = gradient(100, 100);  // 10 000 pixels: 0.1 % is 10 pixels
  Image b = a;
  for (int i = 0; i < 10; ++i) b.rgba[4 * static_cast<std::size_t>(i * 37)] += 3;
  ImageComparison result = compare_images(b, a);
  EXPECT_TRUE(result.passed) << result.message;
  EXPECT_EQ(result.pixels_over, 10u);
  b.rgba[4 * 999] += 3;  // the 11th
  result = compare_images(b, a);
  EXPECT_FALSE(result.passed) << result.message;
  EXPECT_EQ(result.pixels_over, 11u);
  EXPECT_EQ(result.diff.pixel(99, 9), (std::array<std::uint8_t, 4>{255, 220, 0, 255}));
}

TEST(CompareImages, OnePixelBeyondTheLooseBoundFails) {
  const Image a = gradient(100, 100);
  Image b = a;
  b.rgba[4 * 5050 + 2] = static_cast<std::uint8_t>(a.rgba[4 * 5050 + 2] + 33);
  ImageComparison result = compare_images(b, a);
  EXPECT_FALSE(result.passed);
  EXPECT_EQ(result.max_difference, 33);
  EXPECT_EQ(result.pixels_over, 1u);
  EXPECT_EQ(result.diff.pixel(50, 50), (std::array<std::uint8_t, 4>{255, 0, 0, 255}));
  b.rgba[4 * 5050 + 2] = static_cast<std::uint8_t>(a.rgba[4 * 5050 + 2] + 32);
  EXPECT_TRUE(compare_images(b, a).passed);
}

TEST(CompareImages, DifferentSizesFailWithBothSizes) {
  const ImageComparison result = compare_images(gradient(10, 20), gradient(20, 10));
  EXPECT_FALSE(result.passed);
  EXPECT_NE(result.message.find("10x20"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("20x10"), std::string::npos) << result.message;
  EXPECT_TRUE(result.diff.empty());
}

TEST(CompareImages, CustomTolerance) {
  const Image a = gradient(10, 10);
  Image b = a;
  b.rgba[0] += 10;  // one pixel of 100 over the default tight bound: 1 % > 0.1 %
  EXPECT_FALSE(compare_images(b, a).passed);
  ImageTolerance lenient;
  lenient.max_fraction_over = 0.01;
  EXPECT_TRUE(compare_images(b, a, lenient).passed);
  ImageTolerance strict;
  strict.per_channel = 0;
  strict.max_fraction_over = 0.0;
  b = a;
  b.rgba[5] += 1;
  EXPECT_FALSE(compare_images(b, a, strict).passed);
}

}  // namespace
}  // namespace conga::render
