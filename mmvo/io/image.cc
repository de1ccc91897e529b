#include "mmvo/io/image.h"

#include <png.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "mmvo/io/input_error.h"

namespace mmvo {
namespace {

struct FileCloser {
  void operator()(FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<FILE, FileCloser>;

[[noreturn]] void Fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what);
}

// A file that cannot be read or decoded is bad input (exit status 2), not a runtime failure.
[[noreturn]] void FailInput(const std::filesystem::path& path, const std::string& what) {
  throw InputError(path.string() + ": " + what);
}

void PngError(png_structp png, png_const_charp message) {
  throw std::runtime_error(std::string("libpng: ") + message);
}

void PngWarning(png_structp, png_const_charp) {}

template <typename T>
void WritePngRows(const std::filesystem::path& path, const Image<T>& image) {
  constexpr bool kRgb = sizeof(T) == 3;  // Rgb8: three 8-bit channels
  constexpr int kBits = kRgb ? 8 : sizeof(T) * 8;
  File file(std::fopen(path.c_str(), "wb"));
  if (!file) Fail(path, "cannot open for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, PngError, PngWarning);
  png_infop info = png_create_info_struct(png);
  try {
    png_init_io(png, file.get());
    // Fast, fixed settings: level 3 with the Sub/Up filters compresses camera images well at a
    // fraction of the default cost, and fixed settings keep the bytes reproducible.
    png_set_compression_level(png, 3);
    png_set_filter(png, 0, PNG_FILTER_SUB | PNG_FILTER_UP);
    png_set_IHDR(png, info, image.width, image.height, kBits,
                 kRgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    if (kBits == 16) png_set_swap(png);  // PNG is big-endian, memory is little-endian
    for (int y = 0; y < image.height; ++y) {
      png_write_row(png, reinterpret_cast<png_const_bytep>(&image.pixels[size_t(y) * image.width]));
    }
    png_write_end(png, nullptr);
  } catch (const std::exception& e) {
    png_destroy_write_struct(&png, &info);
    Fail(path, e.what());
  }
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0) Fail(path, "write failed (disk full?)");
}

template <typename T>
Image<T> ReadGreyPng(const std::filesystem::path& path) {
  constexpr int kBits = sizeof(T) * 8;
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) FailInput(path, "cannot open for reading");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, PngError, PngWarning);
  png_infop info = png_create_info_struct(png);
  Image<T> image;
  try {
    png_init_io(png, file.get());
    png_read_info(png, info);
    const int bits = png_get_bit_depth(png, info);
    const int colour = png_get_color_type(png, info);
    if (colour != PNG_COLOR_TYPE_GRAY || bits != kBits) {
      throw std::runtime_error("expected a " + std::to_string(kBits) +
                               "-bit grey PNG, found colour type " + std::to_string(colour) +
                               " with " + std::to_string(bits) + " bits");
    }
    if (kBits == 16) png_set_swap(png);
    image = Image<T>(png_get_image_width(png, info), png_get_image_height(png, info));
    for (int y = 0; y < image.height; ++y) {
      png_read_row(png, reinterpret_cast<png_bytep>(&image.pixels[size_t(y) * image.width]),
                   nullptr);
    }
  } catch (const std::exception& e) {
    png_destroy_read_struct(&png, &info, nullptr);
    FailInput(path, e.what());
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace

void WritePng(const std::filesystem::path& path, const Image8& image) { WritePngRows(path, image); }
void WritePng(const std::filesystem::path& path, const Image16& image) {
  WritePngRows(path, image);
}
void WritePng(const std::filesystem::path& path, const ImageRgb& image) {
  WritePngRows(path, image);
}
Image8 ReadPng8(const std::filesystem::path& path) { return ReadGreyPng<uint8_t>(path); }
Image16 ReadPng16(const std::filesystem::path& path) { return ReadGreyPng<uint16_t>(path); }

}  // namespace mmvo
