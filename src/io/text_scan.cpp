#include "io/text_scan.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace foothold::internal {
namespace {

std::string_view StripPlus(std::string_view token) {
  if (token.size() >= 2 && token[0] == '+' && token[1] != '-' && token[1] != '+') {
    return token.substr(1);
  }
  return token;
}

template <typename T>
NumberStatus ParseWhole(std::string_view token, T* out) {
  token = StripPlus(token);
  if (token.empty()) return NumberStatus::kBad;
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, *out);
  if (ptr != end) return NumberStatus::kBad;
  if (ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  if (ec != std::errc()) return NumberStatus::kBad;
  return NumberStatus::kOk;
}

template <typename T>
NumberStatus ParseIntegerAs(std::string_view token, T* out) {
  return ParseWhole(token, out);
}

NumberStatus ParseFloat32(std::string_view token, float* out) {
  const NumberStatus status = ParseWhole(token, out);
  if (status != NumberStatus::kOutOfRange) return status;
  // from_chars reports underflow (a value below the smallest subnormal, or a subnormal) as out of
  // range too; round such values through double.
  double d = 0;
  if (ParseWhole(token, &d) != NumberStatus::kOk || !std::isfinite(d) ||
      std::abs(d) > static_cast<double>(std::numeric_limits<float>::max())) {
    return NumberStatus::kOutOfRange;
  }
  *out = static_cast<float>(d);
  return NumberStatus::kOk;
}

NumberStatus ParseFloat64(std::string_view token, double* out) {
  const NumberStatus status = ParseWhole(token, out);
  if (status != NumberStatus::kOutOfRange) return status;
  // Underflow: a tiny value; anything whose magnitude is below 1 is a denormal or zero.
  long double ld = 0;
  if (ParseWhole(token, &ld) == NumberStatus::kOk && std::abs(ld) < 1.0L) {
    *out = static_cast<double>(ld);
    return NumberStatus::kOk;
  }
  return NumberStatus::kOutOfRange;
}

template <typename T>
NumberStatus IntegerToFloat(std::string_view token, float* out) {
  T v{};
  const NumberStatus status = ParseIntegerAs(token, &v);
  if (status == NumberStatus::kOk) *out = static_cast<float>(v);
  return status;
}

}  // namespace

LineCursor::LineCursor(std::string_view text, std::size_t offset, std::size_t first_number)
    : text_(text), offset_(offset < text.size() ? offset : text.size()), number_(first_number) {}

bool LineCursor::Next(TextLine* line) {
  if (offset_ >= text_.size()) return false;
  const std::size_t newline = text_.find('\n', offset_);
  const std::size_t end = newline == std::string_view::npos ? text_.size() : newline;
  std::string_view text = text_.substr(offset_, end - offset_);
  if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
  line->text = text;
  line->number = number_;
  line->offset = offset_;
  offset_ = newline == std::string_view::npos ? text_.size() : newline + 1;
  ++number_;
  return true;
}

void SplitTokens(std::string_view line, std::vector<std::string_view>* tokens) {
  tokens->clear();
  std::size_t i = 0;
  const std::size_t n = line.size();
  while (i < n) {
    while (i < n && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < n && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) tokens->push_back(line.substr(start, i - start));
  }
}

NumberStatus ParseToFloat(std::string_view token, Scalar s, float* out) {
  switch (s) {
    case Scalar::kI8:
      return IntegerToFloat<std::int8_t>(token, out);
    case Scalar::kU8:
      return IntegerToFloat<std::uint8_t>(token, out);
    case Scalar::kI16:
      return IntegerToFloat<std::int16_t>(token, out);
    case Scalar::kU16:
      return IntegerToFloat<std::uint16_t>(token, out);
    case Scalar::kI32:
      return IntegerToFloat<std::int32_t>(token, out);
    case Scalar::kU32:
      return IntegerToFloat<std::uint32_t>(token, out);
    case Scalar::kI64:
      return IntegerToFloat<std::int64_t>(token, out);
    case Scalar::kU64:
      return IntegerToFloat<std::uint64_t>(token, out);
    case Scalar::kF32:
      return ParseFloat32(token, out);
    case Scalar::kF64: {
      double d = 0;
      const NumberStatus status = ParseFloat64(token, &d);
      if (status != NumberStatus::kOk) return status;
      if (std::isfinite(d) &&
          std::abs(d) > static_cast<double>(std::numeric_limits<float>::max())) {
        return NumberStatus::kOutOfRange;
      }
      *out = static_cast<float>(d);
      return NumberStatus::kOk;
    }
  }
  return NumberStatus::kBad;
}

NumberStatus CheckToken(std::string_view token, Scalar s) {
  if (s == Scalar::kF64) {
    double d = 0;
    return ParseFloat64(token, &d);
  }
  float f = 0;
  return ParseToFloat(token, s, &f);
}

NumberStatus ParseBits32(std::string_view token, Scalar s, std::uint32_t* out) {
  switch (s) {
    case Scalar::kU32:
      return ParseIntegerAs(token, out);
    case Scalar::kI32: {
      std::int32_t v = 0;
      const NumberStatus status = ParseIntegerAs(token, &v);
      if (status == NumberStatus::kOk) *out = static_cast<std::uint32_t>(v);
      return status;
    }
    case Scalar::kF32: {
      if (ParseIntegerAs(token, out) == NumberStatus::kOk) return NumberStatus::kOk;
      float f = 0;
      const NumberStatus status = ParseFloat32(token, &f);
      if (status == NumberStatus::kOk) *out = std::bit_cast<std::uint32_t>(f);
      return status;
    }
    default:
      return NumberStatus::kBad;
  }
}

NumberStatus ParseUnsigned(std::string_view token, std::uint64_t* out) {
  return ParseIntegerAs(token, out);
}

NumberStatus ParseFiniteDouble(std::string_view token, double* out) {
  const NumberStatus status = ParseFloat64(token, out);
  if (status == NumberStatus::kOk && !std::isfinite(*out)) return NumberStatus::kBad;
  return status;
}

}  // namespace foothold::internal
