// A reference LZF compressor (brute-force longest match, independent of the library's
// decompressor under test), for the io tests and the fuzz seed generator. It has no test
// framework dependency.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace foothold::test {

/// A valid LZF block for `in`: at each position the longest earlier match (length 3..264,
/// distance 1..8192) found by brute force, else a literal; literal runs of up to 32 bytes.
inline std::vector<std::byte> LzfCompressReference(const std::vector<std::byte>& in) {
  std::vector<std::byte> out;
  std::vector<std::byte> literal;
  auto flush = [&] {
    if (literal.empty()) return;
    out.push_back(static_cast<std::byte>(literal.size() - 1));
    out.insert(out.end(), literal.begin(), literal.end());
    literal.clear();
  };
  std::size_t i = 0;
  while (i < in.size()) {
    std::size_t best_len = 0;
    std::size_t best_dist = 0;
    const std::size_t max_len = std::min<std::size_t>(264, in.size() - i);
    for (std::size_t dist = 1; dist <= 8192 && dist <= i; ++dist) {
      std::size_t len = 0;
      while (len < max_len && in[i - dist + len] == in[i + len]) ++len;
      if (len > best_len) {
        best_len = len;
        best_dist = dist;
        if (len == max_len) break;
      }
    }
    if (best_len >= 3) {
      flush();
      const std::size_t len = best_len - 2;
      const std::size_t off = best_dist - 1;
      if (len < 7) {
        out.push_back(static_cast<std::byte>((len << 5) | (off >> 8)));
      } else {
        out.push_back(static_cast<std::byte>((7 << 5) | (off >> 8)));
        out.push_back(static_cast<std::byte>(len - 7));
      }
      out.push_back(static_cast<std::byte>(off & 0xff));
      i += best_len;
    } else {
      literal.push_back(in[i++]);
      if (literal.size() == 32) flush();
    }
  }
  flush();
  return out;
}

}  // namespace foothold::test
