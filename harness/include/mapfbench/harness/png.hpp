// An RGB raster and a PNG writer (zlib deflate, one filter per row), enough for the static
// replay images `mapfbench render --png` draws for papers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mapfbench {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

class Image {
 public:
  Image(int width, int height, Rgb fill);
  int width() const { return width_; }
  int height() const { return height_; }
  Rgb at(int x, int y) const { return pixels_[size_t(y) * size_t(width_) + size_t(x)]; }
  void set(int x, int y, Rgb c) {
    if (x >= 0 && y >= 0 && x < width_ && y < height_)
      pixels_[size_t(y) * size_t(width_) + size_t(x)] = c;
  }
  // [x0, x1) x [y0, y1), clipped to the image.
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c);
  // The frame of width `w` just inside [x0, x1) x [y0, y1).
  void frame_rect(int x0, int y0, int x1, int y1, int w, Rgb c);
  // Pixels whose centre lies within `r` of (cx, cy).
  void fill_disc(double cx, double cy, double r, Rgb c);
  // Pixels whose centre lies between r_in and r_out from (cx, cy).
  void ring(double cx, double cy, double r_in, double r_out, Rgb c);

 private:
  int width_, height_;
  std::vector<Rgb> pixels_;
};

// The image as an 8-bit RGB PNG.
std::string encode_png(const Image& image);
// Writes encode_png(image) to `path` (throws Error naming the path).
void save_png(const std::string& path, const Image& image);

}  // namespace mapfbench
