// Plain row-major images and lossless PNG input/output (8-bit grey, 16-bit grey; 8-bit RGB out).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace mmvo {

template <typename T>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<T> pixels;  // row-major, width * height values

  Image() = default;
  Image(int w, int h, T fill = T{}) : width(w), height(h), pixels(size_t(w) * h, fill) {}
  T& at(int x, int y) { return pixels[size_t(y) * width + x]; }
  const T& at(int x, int y) const { return pixels[size_t(y) * width + x]; }
};

using Image8 = Image<uint8_t>;
using Image16 = Image<uint16_t>;
using ImageF = Image<float>;
using Rgb8 = std::array<uint8_t, 3>;
using ImageRgb = Image<Rgb8>;

// Writes a PNG (grey, or RGB for ImageRgb). The bytes depend only on the pixels (fixed zlib level
// and filter), so the same image always gives the same file. Throws std::runtime_error naming the
// path on failure.
void WritePng(const std::filesystem::path& path, const Image8& image);
void WritePng(const std::filesystem::path& path, const Image16& image);
void WritePng(const std::filesystem::path& path, const ImageRgb& image);  // 8-bit RGB

// Reads a grey PNG of the given bit depth; throws naming the path when the file is missing,
// malformed or of another kind.
Image8 ReadPng8(const std::filesystem::path& path);
Image16 ReadPng16(const std::filesystem::path& path);

}  // namespace mmvo
