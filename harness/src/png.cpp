// Raster drawing and the PNG encoder: signature, IHDR, one zlib-compressed IDAT, IEND, each
// chunk with its CRC-32 (PNG specification, ISO/IEC 15948).
#include "mapfbench/harness/png.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "mapfbench/error.hpp"

namespace mapfbench {

Image::Image(int width, int height, Rgb fill)
    : width_(width), height_(height), pixels_(size_t(width) * size_t(height), fill) {
  if (width <= 0 || height <= 0) throw Error("image: width and height must be positive");
}

void Image::fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, width_);
  y1 = std::min(y1, height_);
  for (int y = y0; y < y1; ++y)
    std::fill(pixels_.begin() + std::ptrdiff_t(size_t(y) * size_t(width_) + size_t(x0)),
              pixels_.begin() + std::ptrdiff_t(size_t(y) * size_t(width_) + size_t(x1)), c);
}

void Image::frame_rect(int x0, int y0, int x1, int y1, int w, Rgb c) {
  fill_rect(x0, y0, x1, y0 + w, c);
  fill_rect(x0, y1 - w, x1, y1, c);
  fill_rect(x0, y0, x0 + w, y1, c);
  fill_rect(x1 - w, y0, x1, y1, c);
}

void Image::fill_disc(double cx, double cy, double r, Rgb c) { ring(cx, cy, -1.0, r, c); }

void Image::ring(double cx, double cy, double r_in, double r_out, Rgb c) {
  const int x0 = int(std::floor(cx - r_out)), x1 = int(std::ceil(cx + r_out));
  const int y0 = int(std::floor(cy - r_out)), y1 = int(std::ceil(cy + r_out));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      const double d2 = dx * dx + dy * dy;
      if (d2 <= r_out * r_out && (r_in < 0 || d2 >= r_in * r_in)) set(x, y, c);
    }
}

namespace {

void put_u32(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(char((v >> shift) & 0xFF));
}

void put_chunk(std::string& out, const char type[4], const std::string& data) {
  put_u32(out, uint32_t(data.size()));
  const size_t start = out.size();
  out.append(type, 4);
  out += data;
  // The CRC covers the type and the data, not the length.
  const uLong crc =
      crc32(0L, reinterpret_cast<const Bytef*>(out.data() + start), uInt(out.size() - start));
  put_u32(out, uint32_t(crc));
}

}  // namespace

std::string encode_png(const Image& image) {
  const int w = image.width(), h = image.height();
  // Raw scanlines, each led by filter type 0 (none): replay images are large flat areas, which
  // deflate compresses well without per-row filtering.
  std::string raw;
  raw.reserve(size_t(h) * (1 + 3 * size_t(w)));
  for (int y = 0; y < h; ++y) {
    raw.push_back('\0');
    for (int x = 0; x < w; ++x) {
      const Rgb p = image.at(x, y);
      raw.push_back(char(p.r));
      raw.push_back(char(p.g));
      raw.push_back(char(p.b));
    }
  }
  uLongf packed_size = compressBound(uLong(raw.size()));
  std::string packed(packed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size,
                reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()),
                Z_BEST_COMPRESSION) != Z_OK)
    throw Error("png: zlib compression failed");
  packed.resize(packed_size);

  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  put_u32(ihdr, uint32_t(w));
  put_u32(ihdr, uint32_t(h));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit, RGB, deflate, filter 0, no interlace
  put_chunk(out, "IHDR", ihdr);
  put_chunk(out, "IDAT", packed);
  put_chunk(out, "IEND", "");
  return out;
}

void save_png(const std::string& path, const Image& image) {
  const std::string bytes = encode_png(image);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(path + ": cannot write the image");
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw Error(path + ": write failed");
}

}  // namespace mapfbench
