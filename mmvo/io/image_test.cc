#include "mmvo/io/image.h"

#include <gtest/gtest.h>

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
