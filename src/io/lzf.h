// A small, bounds-checked LZF decompressor (the block format of liblzf by Marc Lehmann, which
// PCD's DATA binary_compressed uses).
//
// An LZF block is a sequence of chunks, each starting with a control byte c:
//  - c < 32: a literal run; the next c + 1 bytes are copied to the output.
//  - c >= 32: a back reference. len = c >> 5 (1..7); when len == 7 the next byte is added to it.
//    The next byte b gives the distance: the copy starts at out - ((c & 0x1f) << 8) - b - 1 and
//    copies len + 2 bytes, one at a time, so that source and destination may overlap (a run).
// The block ends exactly where the input ends.
#pragma once

#include <cstddef>
#include <span>

namespace foothold::internal {

/// Decompresses the LZF block `compressed` into `out`, which must have exactly the decompressed
/// size. Every read and write is bounds-checked, so any input is safe.
/// @throws foothold::ParseError("LZF: <what> at compressed byte <i>") if the block is truncated,
///     refers before the start of the output, would overflow `out`, or decompresses to fewer
///     bytes than out.size().
void LzfDecompress(std::span<const std::byte> compressed, std::span<std::byte> out);

}  // namespace foothold::internal
