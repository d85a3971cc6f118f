#include "io/file_bytes.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "foothold/common/error.h"
#include "foothold/io/read_limits.h"

namespace foothold::internal {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

ByteBuffer ReadFileBytes(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw ParseError(name + ": cannot open: no such file");
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw ParseError(name + ": cannot open: not a regular file");
  }
  File file(std::fopen(name.c_str(), "rb"));
  if (!file) throw ParseError(name + ": cannot open: " + std::strerror(errno));
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw ParseError(name + ": cannot read its size: " + ec.message());
  if (size > kMaxCloudFileBytes) {
    throw ParseError(name + ": " + std::to_string(size) + " bytes is larger than the limit of " +
                     std::to_string(kMaxCloudFileBytes) + " bytes");
  }
  ByteBuffer bytes(static_cast<std::size_t>(size));
  const std::size_t got =
      bytes.size() == 0 ? 0 : std::fread(bytes.data(), 1, bytes.size(), file.get());
  if (got != bytes.size() || std::ferror(file.get()) != 0) {
    throw ParseError(name + ": read " + std::to_string(got) + " of " +
                     std::to_string(bytes.size()) + " bytes");
  }
  return bytes;
}

std::string ReadFileText(const std::filesystem::path& path) {
  const ByteBuffer bytes = ReadFileBytes(path);
  return std::string(reinterpret_cast<const char*>(bytes.span().data()), bytes.size());
}

void WriteFileBytes(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  const std::string name = path.string();
  File file(std::fopen(name.c_str(), "wb"));
  if (!file) throw std::runtime_error(name + ": cannot open for writing: " + std::strerror(errno));
  const std::size_t put =
      bytes.size() == 0 ? 0 : std::fwrite(bytes.data(), 1, bytes.size(), file.get());
  if (put != bytes.size()) {
    throw std::runtime_error(name + ": wrote " + std::to_string(put) + " of " +
                             std::to_string(bytes.size()) + " bytes");
  }
  if (std::fclose(file.release()) != 0) {
    throw std::runtime_error(name + ": cannot close after writing: " + std::strerror(errno));
  }
}

void FailAtLine(std::string_view name, std::size_t line, const std::string& what) {
  throw ParseError(std::string(name) + ":" + std::to_string(line) + ": " + what);
}

void FailAtByte(std::string_view name, std::size_t offset, const std::string& what) {
  throw ParseError(std::string(name) + ": byte " + std::to_string(offset) + ": " + what);
}

std::string Quote(std::string_view token) {
  std::string out = "'";
  const std::size_t n = token.size() < 40 ? token.size() : 40;
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (token.size() > n) out += "...";
  return out + "'";
}

}  // namespace foothold::internal
