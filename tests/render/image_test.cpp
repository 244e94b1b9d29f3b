#include "conga/render/image.hpp"

#include <array>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/stat.h>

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

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

TEST(Image, AFailedPngWriteLeavesTheOldFileIntact) {
  // Regression (issue 17): png_image_write_to_file truncates the target and removes it when the
  // write fails, so an existing picture was lost. A file-size limit makes the write fail part way
  // (root included).
  const std::filesystem::path path = std::filesystem::path(test::output_dir()) / "keep.png";
  write_png(Image(4, 4, {1, 2, 3, 255}), path);
  const std::string before = read_bytes(path);
  Image noisy(512, 512);  // incompressible: far beyond the limit below
  std::uint32_t state = 12345;
  for (std::uint8_t& byte : noisy.rgba) {
    state = state * 1664525u + 1013904223u;
    byte = static_cast<std::uint8_t>(state >> 24);
  }
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 8192;
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  bool threw = false;
  try {
    write_png(noisy, path);
  } catch (const RenderError& error) {
    threw = true;
    EXPECT_NE(std::string(error.what()).find("keep.png"), std::string::npos) << error.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(read_bytes(path), before);
}

TEST(Image, APngWriteRefusesADeviceNode) {
  // Regression (issue 17): as root, a failed write to a device node given as the path unlinked
  // the node; now a non-regular file in the way is refused before anything is written.
  try {
    write_png(Image(2, 2), "/dev/null");
    ADD_FAILURE() << "no exception";
  } catch (const RenderError& error) {
    EXPECT_NE(std::string(error.what()).find("not a regular file"), std::string::npos)
        << error.what();
  }
  struct stat status {};
  ASSERT_EQ(::stat("/dev/null", &status), 0);
  EXPECT_TRUE(S_ISCHR(status.st_mode));
}

/// A PNG whose IHDR claims width × height pixels, followed by a token IDAT (a few bytes, far too
/// few for that size) and IEND: libpng reads the header up to the IDAT before any pixel.
void write_png_header(const std::filesystem::path& path,
                      std::uint32_t width,
                      std::uint32_t height) {
  const auto crc32 = [](const std::vector<std::uint8_t>& bytes) {
    std::uint32_t crc = 0xffffffffu;
    for (const std::uint8_t b : bytes) {
      crc ^= b;
      for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return ~crc;
  };
  const auto big_endian = [](std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8)
      out.push_back(static_cast<std::uint8_t>(v >> shift));
  };
  std::vector<std::uint8_t> file = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  const auto chunk = [&](std::vector<std::uint8_t> type_and_data) {
    big_endian(file, static_cast<std::uint32_t>(type_and_data.size() - 4));
    file.insert(file.end(), type_and_data.begin(), type_and_data.end());
    big_endian(file, crc32(type_and_data));
  };
  std::vector<std::uint8_t> header = {'I', 'H', 'D', 'R'};
  big_endian(header, width);
  big_endian(header, height);
  for (const std::uint8_t b : {8, 6, 0, 0, 0}) header.push_back(b);  // 8-bit RGBA, no interlace
  chunk(header);
  chunk({'I', 'D', 'A', 'T', 0x78, 0x9c, 0x03, 0x00});
  chunk({'I', 'E', 'N', 'D'});
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(file.data()), static_cast<std::streamsize>(file.size()));
}

TEST(Image, ReadingAPngWhoseHeaderClaimsAHugeSizeFailsBeforeAllocating) {
  // Regression (issue 17): 10⁶ × 10⁶ ended in std::bad_alloc, 20000² filled 1.6 GB first.
  for (const auto [w, h] :
       {std::array<std::uint32_t, 2>{1000000, 1000000}, {20000, 20000}, {8193, 1}}) {
    const std::filesystem::path path = std::filesystem::path(test::output_dir()) / "huge.png";
    write_png_header(path, w, h);
    try {
      (void)read_png(path);
      ADD_FAILURE() << w << "x" << h << " accepted";
    } catch (const RenderError& error) {
      EXPECT_NE(std::string(error.what()).find(std::to_string(w) + "x" + std::to_string(h)),
                std::string::npos)
          << error.what();
      EXPECT_NE(std::string(error.what()).find("8192"), std::string::npos) << error.what();
    } catch (const std::bad_alloc&) {
      ADD_FAILURE() << w << "x" << h << ": std::bad_alloc";
    }
  }
}

}  // namespace
}  // namespace conga::render
