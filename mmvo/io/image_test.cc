#include "mmvo/io/image.h"

#include <gtest/gtest.h>
#include <png.h>

#include <fstream>

namespace mmvo {
namespace {

namespace fs = std::filesystem;

fs::path TempPath(const std::string& name) { return fs::temp_directory_path() / name; }

TEST(Png, RoundTrip8And16Bit) {
  Image8 grey(7, 5);
  Image16 wide(7, 5);
  for (int i = 0; i < 35; ++i) {
    grey.pixels[i] = uint8_t(i * 7);
    wide.pixels[i] = uint16_t(i * 1871);
  }
  WritePng(TempPath("mmvo_grey.png"), grey);
  WritePng(TempPath("mmvo_wide.png"), wide);
  EXPECT_EQ(ReadPng8(TempPath("mmvo_grey.png")).pixels, grey.pixels);
  EXPECT_EQ(ReadPng16(TempPath("mmvo_wide.png")).pixels, wide.pixels);
}

TEST(Png, RgbDecodesToItsPixels) {
  ImageRgb colour(4, 3);
  for (int i = 0; i < 12; ++i) colour.pixels[i] = {uint8_t(i * 20), uint8_t(255 - i), uint8_t(i)};
  WritePng(TempPath("mmvo_rgb.png"), colour);
  png_image decoded{};
  decoded.version = PNG_IMAGE_VERSION;
  ASSERT_TRUE(png_image_begin_read_from_file(&decoded, TempPath("mmvo_rgb.png").c_str()));
  EXPECT_EQ(decoded.format & PNG_FORMAT_FLAG_COLOR, PNG_FORMAT_FLAG_COLOR);
  decoded.format = PNG_FORMAT_RGB;
  std::vector<uint8_t> rgb(PNG_IMAGE_SIZE(decoded));
  ASSERT_TRUE(png_image_finish_read(&decoded, nullptr, rgb.data(), 0, nullptr));
  ASSERT_EQ(rgb.size(), 36u);
  for (int i = 0; i < 12; ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(rgb[3 * i + c], colour.pixels[i][c]) << i << " " << c;
  }
}

TEST(Png, WrongDepthAndMissingFileNameThePath) {
  WritePng(TempPath("mmvo_grey2.png"), Image8(3, 3, 9));
  EXPECT_THROW(
      {
        try {
          ReadPng16(TempPath("mmvo_grey2.png"));
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("mmvo_grey2.png"), std::string::npos);
          EXPECT_NE(std::string(e.what()).find("16-bit"), std::string::npos);
          throw;
        }
      },
      std::runtime_error);
  EXPECT_THROW(ReadPng8(TempPath("does_not_exist.png")), std::runtime_error);
}

}  // namespace
}  // namespace mmvo
