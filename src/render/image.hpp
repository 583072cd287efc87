// A linear-RGB float image, its writer (OpenImageIO, format by extension) and its reader.
// Single-valued outputs (depth, primitive id, heat) are stored grey, the value in all three
// channels.
#pragma once

#include <filesystem>
#include <vector>

#include "core/math.hpp"

namespace cb {

struct Image {
  int width = 0, height = 0;
  std::vector<Vec3> pixels;  // row-major, row 0 at the top

  Image() = default;
  Image(int w, int h, Vec3 fill = Vec3(0.0f))
      : width(w), height(h), pixels(std::size_t(w) * std::size_t(h), fill) {}
  Vec3& at(int x, int y) { return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)]; }
  const Vec3& at(int x, int y) const {
    return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)];
  }
};

// Writes through a temporary file renamed into place, so a reader never sees half an image.
// Float formats (.exr, .hdr, .pfm, .tif/.tiff) keep the values; others (.png, .jpg, .ppm, ...)
// get 8 bits, clamped to [0, 1], no transfer curve (the values are written as computed).
// An unknown extension or an unwritable path throws InputError naming the path.
void write_image(const Image& image, const std::filesystem::path& path);

// Throws what write_image would for the path alone (no extension, a format no writer knows,
// the image module missing) without creating a file: called before long work, so that a
// render does not run only to fail at its end.
void check_image_output(const std::filesystem::path& path);

// Reads any image OpenImageIO reads, as float linear RGB (grey images fill all three channels).
// A missing or unreadable file, or a NaN / infinite pixel, throws InputError naming the path.
Image read_image(const std::filesystem::path& path);

}  // namespace cb
