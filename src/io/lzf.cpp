#include "io/lzf.h"

#include <cstdint>
#include <cstring>
#include <string>

#include "foothold/common/error.h"

namespace foothold::internal {
namespace {

[[noreturn]] void Fail(const std::string& what, std::size_t at) {
  throw ParseError("LZF: " + what + " at compressed byte " + std::to_string(at));
}

}  // namespace

void LzfDecompress(std::span<const std::byte> compressed, std::span<std::byte> out) {
  const std::size_t in_size = compressed.size();
  const std::size_t out_size = out.size();
  std::size_t ip = 0;
  std::size_t op = 0;
  while (ip < in_size) {
    const std::size_t chunk = ip;
    const auto ctrl = static_cast<std::uint32_t>(compressed[ip++]);
    if (ctrl < 32) {
      const std::size_t len = ctrl + 1;
      if (len > in_size - ip)
        Fail("literal run of " + std::to_string(len) + " bytes truncated", chunk);
      if (len > out_size - op) Fail("literal run overflows the output", chunk);
      if (32 <= in_size - ip && 32 <= out_size - op) {
        // Fixed-size copy (inlined); the bytes past len are overwritten by the next chunks.
        std::memcpy(out.data() + op, compressed.data() + ip, 32);
      } else {
        std::memcpy(out.data() + op, compressed.data() + ip, len);
      }
      ip += len;
      op += len;
      continue;
    }
    std::size_t len = ctrl >> 5;
    if (len == 7) {
      if (ip >= in_size) Fail("back reference length truncated", chunk);
      len += static_cast<std::size_t>(compressed[ip++]);
    }
    len += 2;
    if (ip >= in_size) Fail("back reference distance truncated", chunk);
    const std::size_t distance =
        ((std::size_t{ctrl} & 0x1f) << 8) + static_cast<std::size_t>(compressed[ip++]) + 1;
    if (distance > op) Fail("back reference before the start of the output", chunk);
    if (len > out_size - op) Fail("back reference overflows the output", chunk);
    std::byte* dst = out.data() + op;
    const std::byte* src = dst - distance;
    if (distance >= 8 && len + 8 <= out_size - op) {
      // 8 bytes at a time: with distance >= 8 each chunk reads only bytes already final, and
      // the overshoot (< 8 bytes, inside `out`) is overwritten by the next chunks.
      for (std::size_t i = 0; i < len; i += 8) std::memcpy(dst + i, src + i, 8);
    } else {
      for (std::size_t i = 0; i < len; ++i) dst[i] = src[i];  // Overlapping run.
    }
    op += len;
  }
  if (op != out_size) {
    Fail("block decompresses to " + std::to_string(op) + " bytes, expected " +
             std::to_string(out_size),
         in_size);
  }
}

}  // namespace foothold::internal
