// Turning a fuzzer's bytes into values: a cursor over the input that never reads past its end
// (missing bytes read as zero), and the checks the targets share. Header-only, fuzz targets only.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"

namespace foothold::fuzz {

/// Stops the fuzzer with a crash report when `condition` is false (libFuzzer saves the input).
inline void Check(bool condition) {
  if (!condition) __builtin_trap();
}

/// Whether every coefficient is finite.
template <typename Derived>
bool Finite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }
  std::size_t remaining() const { return pos_ < size_ ? size_ - pos_ : 0; }

  std::uint8_t Byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  template <typename T>
  T Raw() {
    unsigned char bytes[sizeof(T)] = {};
    for (std::size_t i = 0; i < sizeof(T); ++i) bytes[i] = Byte();
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }

  /// A value in [0, n).
  int Choice(int n) { return static_cast<int>(Byte() % static_cast<unsigned>(n)); }
  bool Flag() { return (Byte() & 1) != 0; }

  /// A double of any kind, chosen by a tag byte: a special value (0, +-1, the limits of the
  /// patch rules, NaN, inf, ...), a raw 8-byte double, or a 16-bit integer times a power of ten
  /// from 1e-6 to 1e3 (the physically sensible range, where the interesting geometry is).
  double Double() {
    const std::uint8_t tag = Byte();
    if (tag < 24) return kSpecial[tag % std::size(kSpecial)];
    if (tag < 40) return Raw<double>();
    const double scale = std::pow(10.0, static_cast<int>(tag % 10) - 6);
    return Raw<std::int16_t>() * scale;
  }

  /// A double in the physically sensible range only (no raw doubles, no NaN or inf): a 16-bit
  /// integer times a power of ten from 1e-5 to 1e-1 (so at most about 3.3 km).
  double Physical() {
    const std::uint8_t tag = Byte();
    const double scale = std::pow(10.0, static_cast<int>(tag % 5) - 5);
    return Raw<std::int16_t>() * scale;
  }

 private:
  static constexpr double kSpecial[] = {
      0.0,
      1.0,
      -1.0,
      0.5,
      std::numbers::pi / 2,
      std::numbers::pi,
      2 * std::numbers::pi,
      1e-9,
      -1e-9,
      1e-3,
      0.1,
      1e9,
      1e-300,
      1e300,
      std::numeric_limits<double>::denorm_min(),
      std::numeric_limits<double>::min(),
      std::numeric_limits<double>::max(),
      std::numeric_limits<double>::epsilon(),
      std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(),
      std::numbers::pi / 2 - 1e-12,
      1.0 - 1e-15,
      1.0 + 1e-15,
  };
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

/// Checks that `back` (a cloud written and read again) is `cloud`: the grid, the colours and the
/// points bit for bit.
inline void CheckSameCloud(const PointCloud& back, const PointCloud& cloud) {
  Check(back.width == cloud.width && back.height == cloud.height);
  Check(back.points.size() == cloud.points.size());
  Check(back.rgba == cloud.rgba);
  Check(cloud.points.empty() || std::memcmp(back.points.data(), cloud.points.data(),
                                            cloud.points.size() * sizeof(cloud.points[0])) == 0);
}

}  // namespace foothold::fuzz
