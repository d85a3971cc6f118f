// Private: the scalar types of PCD fields and PLY properties, and their bulk binary decoding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace foothold::internal {

enum class Scalar : std::uint8_t { kI8, kU8, kI16, kU16, kI32, kU32, kI64, kU64, kF32, kF64 };

/// Bytes of one value: 1, 2, 4 or 8.
int ScalarSize(Scalar s);
/// 'I', 'U' or 'F' (the PCD TYPE letter).
char ScalarTypeChar(Scalar s);
/// The scalar of a PCD TYPE letter and SIZE (F only with 4 or 8), or nullopt.
std::optional<Scalar> ScalarFromPcd(char type, std::uint64_t size);
/// The scalar of a PLY type name (char, uchar, ..., int8, uint8, ..., float32, float64), or
/// nullopt.
std::optional<Scalar> ScalarFromPlyName(std::string_view name);
/// The PLY type name written for a scalar ("float", "uchar", ...).
std::string_view PlyName(Scalar s);
/// True for the integer scalars.
inline bool IsInteger(Scalar s) { return s != Scalar::kF32 && s != Scalar::kF64; }

/// Decodes n values of type s at src, src + stride, ..., byte-swapping each when `swap`, into
/// dst[0], dst[dst_stride], ... as float. F32 values are copied bit for bit (NaN payloads kept);
/// F64 values are rounded; integers are converted.
/// @returns the index of the first F64 value that is finite but beyond the float range (nothing
///     is written for it or after it), or n when all fit.
std::size_t DecodeToFloat(Scalar s, bool swap, const std::byte* src, std::size_t stride,
                          std::size_t n, float* dst, std::size_t dst_stride);

/// Copies n 4-byte values at src, src + stride, ... into dst bit for bit (byte-swapped when
/// `swap`).
void DecodeBits32(bool swap, const std::byte* src, std::size_t stride, std::size_t n,
                  std::uint32_t* dst);

/// Reads one integer value of type s (a PLY list count) at src.
/// @returns nullopt when s is not an integer type or the value is negative.
std::optional<std::uint64_t> DecodeCount(Scalar s, bool swap, const std::byte* src);

/// Whether binary data must be byte-swapped to read a file of the given byte order here.
bool NeedsSwap(bool file_is_big_endian);

}  // namespace foothold::internal
