// Private: whole-file reads and writes for the cloud readers and writers.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace foothold::internal {

/// A byte buffer that is not zero-filled on allocation (it is overwritten at once).
class ByteBuffer {
 public:
  explicit ByteBuffer(std::size_t size)
      : data_(std::make_unique_for_overwrite<std::byte[]>(size)), size_(size) {}
  std::byte* data() { return data_.get(); }
  std::span<const std::byte> span() const { return {data_.get(), size_}; }
  std::span<std::byte> span() { return {data_.get(), size_}; }
  std::size_t size() const { return size_; }

 private:
  std::unique_ptr<std::byte[]> data_;
  std::size_t size_;
};

/// The bytes of a regular file of at most kMaxCloudFileBytes.
/// @throws foothold::ParseError naming the file if it is missing, not a regular file, too large
///     or cannot be read.
ByteBuffer ReadFileBytes(const std::filesystem::path& path);

/// The text of a regular file of at most kMaxCloudFileBytes (patch, map and config files).
/// @throws foothold::ParseError as ReadFileBytes.
std::string ReadFileText(const std::filesystem::path& path);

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
