// The limits every foothold cloud reader enforces, so that hostile or corrupt input fails with a
// foothold::ParseError instead of exhausting memory. Beyond these, allocations are bounded by
// the input: a reader never allocates for more points than the bytes it was given can hold.
#pragma once

#include <cstddef>
#include <cstdint>

namespace foothold {

/// Largest file a reader loads (bytes): 4 GiB.
inline constexpr std::uint64_t kMaxCloudFileBytes = std::uint64_t{4} << 30;
/// Most points (or depth pixels) in one cloud: 2^27 = 134 217 728 (1.5 GiB of float xyz).
inline constexpr std::uint64_t kMaxCloudPoints = std::uint64_t{1} << 27;
/// Most fields (PCD) or properties (PLY) per point, and most elements in a PLY header.
inline constexpr std::size_t kMaxCloudFields = 1024;
/// Largest PCD COUNT of one field.
inline constexpr std::uint64_t kMaxFieldCount = std::uint64_t{1} << 16;
/// Largest header (bytes) of a PCD or PLY file.
inline constexpr std::size_t kMaxHeaderBytes = std::size_t{1} << 20;

}  // namespace foothold
