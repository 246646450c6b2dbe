#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace spinpdr::render {

/// An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb& o) const { return !(*this == o); }
};

/// A rendered figure: rows top to bottom, RGB per pixel.
struct Image {
  int width_px = 0, height_px = 0;
  std::vector<std::uint8_t> rgb;  ///< width_px * height_px * 3
  Rgb at(int x_px, int y_px) const {
    const auto i = 3 * (static_cast<std::size_t>(y_px) * static_cast<std::size_t>(width_px) +
                        static_cast<std::size_t>(x_px));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

/// PNG bytes at a fixed compression level, with no time stamp or other varying chunk: the same
/// image gives the same bytes.
std::string encode_png(const Image& image);
/// Decodes PNG bytes (for tests and the report); throws std::runtime_error when invalid.
Image decode_png(const std::string& png);
/// encode_png, written atomically (io::write_file_atomically).
void write_png(const std::string& path, const Image& image);

/// The colour-blind-safe palette of Okabe and Ito (2008) without black, which is reserved for
/// ground truth: vermillion, blue, bluish green, orange, reddish purple, sky blue, yellow.
const std::vector<Rgb>& okabe_ito();
/// The i-th colour of okabe_ito(), repeating after seven: for things that are no algorithm
/// (particle snapshots). Algorithms have their own fixed colours: algorithm_style (palette.h).
Rgb series_colour(std::size_t i);

}  // namespace spinpdr::render
