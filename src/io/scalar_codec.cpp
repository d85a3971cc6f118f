#include "io/scalar_codec.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace foothold::internal {
namespace {

template <typename U>
U ByteSwap(U v) {
  if constexpr (sizeof(U) == 1) {
    return v;
  } else if constexpr (sizeof(U) == 2) {
    return static_cast<U>(__builtin_bswap16(v));
  } else if constexpr (sizeof(U) == 4) {
    return static_cast<U>(__builtin_bswap32(v));
  } else {
    return static_cast<U>(__builtin_bswap64(v));
  }
}

template <std::size_t N>
struct UintOfSize;
template <>
struct UintOfSize<1> {
  using type = std::uint8_t;
};
template <>
struct UintOfSize<2> {
  using type = std::uint16_t;
};
template <>
struct UintOfSize<4> {
  using type = std::uint32_t;
};
template <>
struct UintOfSize<8> {
  using type = std::uint64_t;
};

/// Loads one T from unaligned bytes, byte-swapped when kSwap.
template <typename T, bool kSwap>
T Load(const std::byte* p) {
  using U = typename UintOfSize<sizeof(T)>::type;
  U raw;
  std::memcpy(&raw, p, sizeof(U));
  if constexpr (kSwap) raw = ByteSwap(raw);
  return std::bit_cast<T>(raw);
}

template <typename T, bool kSwap>
std::size_t DecodeColumn(const std::byte* src, std::size_t stride, std::size_t n, float* dst,
                         std::size_t dst_stride) {
  for (std::size_t i = 0; i < n; ++i) {
    const T v = Load<T, kSwap>(src + i * stride);
    if constexpr (std::is_same_v<T, double>) {
      if (std::isfinite(v) &&
          std::abs(v) > static_cast<double>(std::numeric_limits<float>::max())) {
        return i;
      }
    }
    dst[i * dst_stride] = static_cast<float>(v);
  }
  return n;
}

template <bool kSwap>
std::size_t DecodeDispatch(Scalar s, const std::byte* src, std::size_t stride, std::size_t n,
                           float* dst, std::size_t dst_stride) {
  switch (s) {
    case Scalar::kI8:
      return DecodeColumn<std::int8_t, kSwap>(src, stride, n, dst, dst_stride);
    case Scalar::kU8:
      return DecodeColumn<std::uint8_t, kSwap>(src, stride, n, dst, dst_stride);
    case Scalar::kI16:
      return DecodeColumn<std::int16_t, kSwap>(src, stride, n, dst, dst_stride);
    case Scalar::kU16:
      return DecodeColumn<std::uint16_t, kSwap>(src, stride, n, dst, dst_stride);
    case Scalar::kI32:
      return DecodeColumn<std::int32_t, kSwap>(src, stride, n, dst, dst_stride);
    case Scalar::kU32:
      return DecodeColumn<std::uint32_t, kSwap>(src, stride, n, dst, dst_stride);
    case Scalar::kI64:
      return DecodeColumn<std::int64_t, kSwap>(src, stride, n, dst, dst_stride);
    case Scalar::kU64:
      return DecodeColumn<std::uint64_t, kSwap>(src, stride, n, dst, dst_stride);
    case Scalar::kF32:
      return DecodeColumn<float, kSwap>(src, stride, n, dst, dst_stride);
    case Scalar::kF64:
      return DecodeColumn<double, kSwap>(src, stride, n, dst, dst_stride);
  }
  return n;
}

template <typename T, bool kSwap>
std::optional<std::uint64_t> CountOf(const std::byte* src) {
  const T v = Load<T, kSwap>(src);
  if constexpr (std::is_signed_v<T>) {
    if (v < 0) return std::nullopt;
  }
  return static_cast<std::uint64_t>(v);
}

template <bool kSwap>
std::optional<std::uint64_t> CountDispatch(Scalar s, const std::byte* src) {
  switch (s) {
    case Scalar::kI8:
      return CountOf<std::int8_t, kSwap>(src);
    case Scalar::kU8:
      return CountOf<std::uint8_t, kSwap>(src);
    case Scalar::kI16:
      return CountOf<std::int16_t, kSwap>(src);
    case Scalar::kU16:
      return CountOf<std::uint16_t, kSwap>(src);
    case Scalar::kI32:
      return CountOf<std::int32_t, kSwap>(src);
    case Scalar::kU32:
      return CountOf<std::uint32_t, kSwap>(src);
    case Scalar::kI64:
      return CountOf<std::int64_t, kSwap>(src);
    case Scalar::kU64:
      return CountOf<std::uint64_t, kSwap>(src);
    case Scalar::kF32:
    case Scalar::kF64:
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

int ScalarSize(Scalar s) {
  switch (s) {
    case Scalar::kI8:
    case Scalar::kU8:
      return 1;
    case Scalar::kI16:
    case Scalar::kU16:
      return 2;
    case Scalar::kI32:
    case Scalar::kU32:
    case Scalar::kF32:
      return 4;
    case Scalar::kI64:
    case Scalar::kU64:
    case Scalar::kF64:
      return 8;
  }
  return 1;
}

char ScalarTypeChar(Scalar s) {
  switch (s) {
    case Scalar::kI8:
    case Scalar::kI16:
    case Scalar::kI32:
    case Scalar::kI64:
      return 'I';
    case Scalar::kU8:
    case Scalar::kU16:
    case Scalar::kU32:
    case Scalar::kU64:
      return 'U';
    case Scalar::kF32:
    case Scalar::kF64:
      return 'F';
  }
  return 'F';
}

std::optional<Scalar> ScalarFromPcd(char type, std::uint64_t size) {
  switch (type) {
    case 'I':
      if (size == 1) return Scalar::kI8;
      if (size == 2) return Scalar::kI16;
      if (size == 4) return Scalar::kI32;
      if (size == 8) return Scalar::kI64;
      return std::nullopt;
    case 'U':
      if (size == 1) return Scalar::kU8;
      if (size == 2) return Scalar::kU16;
      if (size == 4) return Scalar::kU32;
      if (size == 8) return Scalar::kU64;
      return std::nullopt;
    case 'F':
      if (size == 4) return Scalar::kF32;
      if (size == 8) return Scalar::kF64;
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

std::optional<Scalar> ScalarFromPlyName(std::string_view name) {
  if (name == "char" || name == "int8") return Scalar::kI8;
  if (name == "uchar" || name == "uint8") return Scalar::kU8;
  if (name == "short" || name == "int16") return Scalar::kI16;
  if (name == "ushort" || name == "uint16") return Scalar::kU16;
  if (name == "int" || name == "int32") return Scalar::kI32;
  if (name == "uint" || name == "uint32") return Scalar::kU32;
  if (name == "float" || name == "float32") return Scalar::kF32;
  if (name == "double" || name == "float64") return Scalar::kF64;
  return std::nullopt;
}

std::string_view PlyName(Scalar s) {
  switch (s) {
    case Scalar::kI8:
      return "char";
    case Scalar::kU8:
      return "uchar";
    case Scalar::kI16:
      return "short";
    case Scalar::kU16:
      return "ushort";
    case Scalar::kI32:
      return "int";
    case Scalar::kU32:
      return "uint";
    case Scalar::kF32:
      return "float";
    case Scalar::kF64:
      return "double";
    case Scalar::kI64:
    case Scalar::kU64:
      break;  // PLY has no 64-bit integers.
  }
  return "double";
}

std::size_t DecodeToFloat(Scalar s, bool swap, const std::byte* src, std::size_t stride,
                          std::size_t n, float* dst, std::size_t dst_stride) {
  return swap ? DecodeDispatch<true>(s, src, stride, n, dst, dst_stride)
              : DecodeDispatch<false>(s, src, stride, n, dst, dst_stride);
}

void DecodeBits32(bool swap, const std::byte* src, std::size_t stride, std::size_t n,
                  std::uint32_t* dst) {
  if (swap) {
    for (std::size_t i = 0; i < n; ++i) dst[i] = Load<std::uint32_t, true>(src + i * stride);
  } else {
    for (std::size_t i = 0; i < n; ++i) dst[i] = Load<std::uint32_t, false>(src + i * stride);
  }
}

std::optional<std::uint64_t> DecodeCount(Scalar s, bool swap, const std::byte* src) {
  return swap ? CountDispatch<true>(s, src) : CountDispatch<false>(s, src);
}

bool NeedsSwap(bool file_is_big_endian) {
  return file_is_big_endian != (std::endian::native == std::endian::big);
}

}  // namespace foothold::internal
