// Private: whole-file reads and writes for the cloud readers and writers.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace foothold::internal {

/// The bytes of a regular file of at most kMaxCloudFileBytes.
/// @throws foothold::ParseError naming the file if it is missing, not a regular file, too large
///     or cannot be read.
std::vector<std::byte> ReadFileBytes(const std::filesystem::path& path);

/// Writes `bytes` to `path`, replacing it.
/// @throws std::runtime_error naming the file if it cannot be written.
void WriteFileBytes(const std::filesystem::path& path, std::span<const std::byte> bytes);

/// A view of bytes as text (for the text parts of a file).
inline std::string_view AsText(std::span<const std::byte> bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

/// Throws foothold::ParseError("<name>:<line>: <what>").
[[noreturn]] void FailAtLine(std::string_view name, std::size_t line, const std::string& what);
/// Throws foothold::ParseError("<name>: byte <offset>: <what>").
[[noreturn]] void FailAtByte(std::string_view name, std::size_t offset, const std::string& what);

/// A token quoted for an error message, cut to at most 40 characters.
std::string Quote(std::string_view token);

}  // namespace foothold::internal
