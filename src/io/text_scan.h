// Private: line and token scanning and number parsing (std::from_chars) for the text parts of
// PCD and PLY files.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "io/scalar_codec.h"

namespace foothold::internal {

/// One line of text, without its '\n' or a trailing '\r'.
struct TextLine {
  std::string_view text;
  std::size_t number = 0;  ///< 1-based line number in the file.
  std::size_t offset = 0;  ///< Byte offset of the line's first character in the file.
};

/// Walks the lines of `text` starting at byte `offset`, which is line `first_number`.
class LineCursor {
 public:
  LineCursor(std::string_view text, std::size_t offset, std::size_t first_number);
  /// The next line; false at the end of the text. A last line without '\n' counts.
  bool Next(TextLine* line);
  /// Byte offset just after the last line returned (past its '\n').
  std::size_t offset() const { return offset_; }
  /// The number the next line will have.
  std::size_t next_number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t offset_;
  std::size_t number_;
};

/// Splits `line` at spaces and tabs into `tokens` (cleared first).
void SplitTokens(std::string_view line, std::vector<std::string_view>* tokens);

enum class NumberStatus { kOk, kBad, kOutOfRange };

/// Parses a whole token as a value of scalar type s and converts it to float (F32 tokens are
/// parsed directly as float, correctly rounded; "nan" and "inf" are accepted for F types; a
/// leading '+' is accepted). Integers must fit their type.
NumberStatus ParseToFloat(std::string_view token, Scalar s, float* out);
/// Checks that a whole token is a value of scalar type s (for a field that is skipped).
NumberStatus CheckToken(std::string_view token, Scalar s);
/// Parses a colour token into 32 raw bits: an integer of a 4-byte integer type, or for F32 either
/// a non-negative integer below 2^32 (PCL writes a float rgb that way) or a float whose bits are
/// taken.
NumberStatus ParseBits32(std::string_view token, Scalar s, std::uint32_t* out);
/// Parses a whole token as an unsigned decimal integer.
NumberStatus ParseUnsigned(std::string_view token, std::uint64_t* out);
/// Parses a whole token as a finite double.
NumberStatus ParseFiniteDouble(std::string_view token, double* out);

}  // namespace foothold::internal
