#include "conga/render/image.hpp"

#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "conga/render/error.hpp"
#include "render_test_support.hpp"

namespace conga::render {
namespace {

TEST(Image, ConstructionFillsAndIndexesTopRowFirst) {
  Image image(3, 2, {1, 2, 3, 4});
  ASSERT_EQ(image.rgba.size(), 3u * 2u * 4u);
  EXPECT_EQ(image.pixel(2, 1), (std::array<std::uint8_t, 4>{1, 2, 3, 4}));
  image.set_pixel(1, 0, {9, 8, 7, 6});
  EXPECT_EQ(image.rgba[4], 9);  // (1, 0) is the second pixel of the first row
  EXPECT_EQ(image.pixel(1, 0)[3], 6);
  EXPECT_FALSE(image.empty());
  EXPECT_TRUE(Image().empty());
}

TEST(Image, OutOfRangeAccessThrows) {
  const Image image(4, 4);
  EXPECT_THROW((void)image.pixel(4, 0), std::out_of_range);
  EXPECT_THROW((void)image.pixel(0, -1), std::out_of_range);
  EXPECT_THROW(Image(-1, 2), std::invalid_argument);
}

TEST(Image, PngRoundTripIsExact) {
  Image image(17, 5);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      image.set_pixel(x, y,
                      {static_cast<std::uint8_t>(15 * x), static_cast<std::uint8_t>(50 * y),
                       static_cast<std::uint8_t>(x * y), static_cast<std::uint8_t>(255 - x)});
    }
  }
  const std::filesystem::path path = std::filesystem::path(test::output_dir()) / "roundtrip.png";
  write_png(image, path);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_EQ(back.rgba, image.rgba);
}

TEST(Image, ReadingAMissingOrBrokenFileNamesIt) {
  const std::filesystem::path missing = std::filesystem::path(test::output_dir()) / "nope.png";
  try {
    (void)read_png(missing);
    FAIL() << "expected RenderError";
  } catch (const RenderError& error) {
    EXPECT_NE(std::string(error.what()).find("nope.png"), std::string::npos) << error.what();
  }
  EXPECT_THROW((void)read_png(std::filesystem::path(CONGA_TEST_DATA_DIR) / "golden" / "README.md"),
               RenderError);
}

TEST(Image, WritingAnEmptyImageOrToABadPathFails) {
  EXPECT_THROW(write_png(Image(), std::filesystem::path(test::output_dir()) / "empty.png"),
               std::invalid_argument);
  EXPECT_THROW(write_png(Image(2, 2), "/nonexistent-directory/x.png"), RenderError);
}

}  // namespace
}  // namespace conga::render
