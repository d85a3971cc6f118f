// A minimal PNG encoder for tests (stored, uncompressed deflate blocks), so that the tests can
// make depth images of any size and kind without linking libpng.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace foothold::test {

inline std::uint32_t Crc32(const std::vector<std::uint8_t>& bytes, std::size_t begin) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = begin; i < bytes.size(); ++i) c = table[(c ^ bytes[i]) & 0xff] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

inline void PutBigEndian32(std::vector<std::uint8_t>* out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out->push_back(static_cast<std::uint8_t>(v >> shift));
}

inline void PutChunk(std::vector<std::uint8_t>* png, const char* type,
                     const std::vector<std::uint8_t>& data) {
  PutBigEndian32(png, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = png->size();
  png->insert(png->end(), type, type + 4);
  png->insert(png->end(), data.begin(), data.end());
  std::vector<std::uint8_t> crc_input(png->begin() + static_cast<long>(start), png->end());
  PutBigEndian32(png, Crc32(crc_input, 0));
}

/// A PNG of the given IHDR fields whose scanlines (without filter bytes) are `rows`.
inline std::vector<std::byte> EncodePng(std::uint32_t width, std::uint32_t height, int bit_depth,
                                        int color_type, const std::vector<std::uint8_t>& rows) {
  std::vector<std::uint8_t> raw;  // Scanlines, each with filter type 0.
  const std::size_t row_bytes = height == 0 ? 0 : rows.size() / height;
  for (std::uint32_t r = 0; r < height; ++r) {
    raw.push_back(0);
    raw.insert(raw.end(), rows.begin() + static_cast<long>(r * row_bytes),
               rows.begin() + static_cast<long>((r + 1) * row_bytes));
  }
  std::vector<std::uint8_t> z = {0x78, 0x01};  // zlib header: deflate, 32K window.
  std::size_t pos = 0;
  do {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
    z.push_back(pos + n == raw.size() ? 1 : 0);  // BFINAL, BTYPE = stored.
    z.push_back(static_cast<std::uint8_t>(n & 0xff));
    z.push_back(static_cast<std::uint8_t>(n >> 8));
    z.push_back(static_cast<std::uint8_t>(~n & 0xff));
    z.push_back(static_cast<std::uint8_t>((~n >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + static_cast<long>(pos),
             raw.begin() + static_cast<long>(pos + n));
    pos += n;
  } while (pos < raw.size());
  std::uint32_t a = 1;
  std::uint32_t b = 0;
  for (std::uint8_t v : raw) {
    a = (a + v) % 65521;
    b = (b + a) % 65521;
  }
  PutBigEndian32(&z, (b << 16) | a);

  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> ihdr;
  PutBigEndian32(&ihdr, width);
  PutBigEndian32(&ihdr, height);
  ihdr.push_back(static_cast<std::uint8_t>(bit_depth));
  ihdr.push_back(static_cast<std::uint8_t>(color_type));
  ihdr.push_back(0);  // compression
  ihdr.push_back(0);  // filter
  ihdr.push_back(0);  // interlace
  PutChunk(&png, "IHDR", ihdr);
  PutChunk(&png, "IDAT", z);
  PutChunk(&png, "IEND", {});
  std::vector<std::byte> out(png.size());
  for (std::size_t i = 0; i < png.size(); ++i) out[i] = static_cast<std::byte>(png[i]);
  return out;
}

/// A 16-bit grayscale PNG of `depth` (row-major, width x height).
inline std::vector<std::byte> EncodeDepthPng(std::uint32_t width, std::uint32_t height,
                                             const std::vector<std::uint16_t>& depth) {
  std::vector<std::uint8_t> rows;
  for (std::uint16_t d : depth) {
    rows.push_back(static_cast<std::uint8_t>(d >> 8));  // PNG samples are big-endian.
    rows.push_back(static_cast<std::uint8_t>(d & 0xff));
  }
  return EncodePng(width, height, 16, 0, rows);
}

}  // namespace foothold::test
