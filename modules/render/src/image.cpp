#include "spinpdr/render/image.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

#include "spinpdr/io/text_files.h"

namespace spinpdr::render {

std::string encode_png(const Image& image) {
  cv::Mat rgb(image.height_px, image.width_px, CV_8UC3,
              const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<uchar> buf;
  // Compression set explicitly: OpenCV's default could change between versions. libpng
  // writes no tIME chunk unless asked, so the bytes depend on the pixels alone. Run-length
  // matches only (zlib's Z_RLE, which ignores the level): a quarter to a third less time than level
  // 6's full search (most of what remains is libpng's row filters), for files between 3 % smaller
  // and 27 % larger (the step figure) than with it.
  const std::vector<int> params = {cv::IMWRITE_PNG_COMPRESSION, 1, cv::IMWRITE_PNG_STRATEGY,
                                   cv::IMWRITE_PNG_STRATEGY_RLE};
  if (!cv::imencode(".png", bgr, buf, params)) throw std::runtime_error("PNG encoding failed");
  return std::string(buf.begin(), buf.end());
}

Image decode_png(const std::string& png) {
  const std::vector<uchar> buf(png.begin(), png.end());
  const cv::Mat bgr = cv::imdecode(buf, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error("not a decodable PNG image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  Image out;
  out.width_px = rgb.cols;
  out.height_px = rgb.rows;
  out.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  return out;
}

void write_png(const std::string& path, const Image& image) {
  io::write_file_atomically(path, encode_png(image));
}

const std::vector<Rgb>& okabe_ito() {
  static const std::vector<Rgb> palette = {{213, 94, 0},  {0, 114, 178},   {0, 158, 115},
                                           {230, 159, 0}, {204, 121, 167}, {86, 180, 233},
                                           {240, 228, 66}};
  return palette;
}

Rgb series_colour(std::size_t i) {
  return okabe_ito()[i % okabe_ito().size()];
}

}  // namespace spinpdr::render
