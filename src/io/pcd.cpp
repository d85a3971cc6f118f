#include "foothold/io/pcd.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "foothold/common/error.h"
#include "foothold/io/read_limits.h"
#include "io/file_bytes.h"
#include "io/lzf.h"
#include "io/number_text.h"
#include "io/scalar_codec.h"
#include "io/text_scan.h"

namespace foothold {
namespace {

using internal::LzfDecompress;

using internal::FailAtByte;
using internal::FailAtLine;
using internal::NumberStatus;
using internal::Quote;
using internal::Scalar;

enum class PcdData { kAscii, kBinary, kBinaryCompressed };

/// LZF expands at most 88 times: a 3-byte back reference makes 264 bytes (io/lzf.h).
constexpr std::uint64_t kLzfMaxExpansion = 88;

struct PcdField {
  FieldInfo info;
  Scalar scalar = Scalar::kF32;
  std::uint64_t bytes = 0;        ///< size * count.
  std::uint64_t offset = 0;       ///< Byte offset within one point (binary).
  std::uint64_t first_value = 0;  ///< Index of its first value on an ascii line.
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0;
  std::uint64_t height = 0;
  std::uint64_t points = 0;
  bool has_viewpoint = false;
  std::array<double, 7> viewpoint{};
  PcdData data = PcdData::kBinary;
  std::size_t data_offset = 0;  ///< First byte after the DATA line.
  std::size_t data_line = 0;    ///< Line number of the first line after DATA.
  std::uint64_t point_bytes = 0;
  std::uint64_t values_per_point = 0;
  int x = -1;
  int y = -1;
  int z = -1;
  int colour = -1;
};

enum Keyword {
  kVersion,
  kFields,
  kSize,
  kType,
  kCount,
  kWidth,
  kHeight,
  kViewpoint,
  kPoints,
  kData,
  kKeywordCount
};

constexpr std::array<const char*, kKeywordCount> kKeywordNames = {
    "VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};

std::optional<Keyword> KeywordOf(std::string_view token) {
  if (token == "COLUMNS") return kFields;
  for (int k = 0; k < kKeywordCount; ++k) {
    if (token == kKeywordNames[static_cast<std::size_t>(k)]) return static_cast<Keyword>(k);
  }
  return std::nullopt;
}

std::string TypeName(const FieldInfo& f) {
  return std::string(1, f.type) + std::to_string(f.size_bytes);
}

bool EqualsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char c = a[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != b[i]) return false;
  }
  return true;
}

/// Parses the header lines up to and including DATA.
class HeaderParser {
 public:
  HeaderParser(std::string_view text, std::string_view name) : text_(text), name_(name) {}

  PcdHeader Parse() {
    const std::string_view header_text = text_.substr(0, std::min(text_.size(), kMaxHeaderBytes));
    internal::LineCursor cursor(header_text, 0, 1);
    internal::TextLine line;
    while (true) {
      if (!cursor.Next(&line)) {
        if (header_text.size() < text_.size()) {
          FailAtLine(name_, cursor.next_number() - 1,
                     "no DATA line in the first " + std::to_string(kMaxHeaderBytes) +
                         " bytes (the header limit)");
        }
        FailAtLine(name_, cursor.next_number() - 1,
                   "the file ends before a DATA line (not a PCD file, or truncated header)");
      }
      internal::SplitTokens(line.text, &tokens_);
      if (tokens_.empty() || tokens_[0][0] == '#') continue;
      const std::optional<Keyword> keyword = KeywordOf(tokens_[0]);
      if (!keyword) {
        FailAtLine(name_, line.number, "unknown header keyword " + Quote(tokens_[0]));
      }
      if (line_of_[*keyword] != 0) {
        FailAtLine(name_, line.number,
                   std::string(kKeywordNames[*keyword]) + " repeated (first on line " +
                       std::to_string(line_of_[*keyword]) + ")");
      }
      line_of_[*keyword] = line.number;
      values_[*keyword].assign(tokens_.begin() + 1, tokens_.end());
      if (*keyword == kData) {
        header_.data_offset = cursor.offset();
        header_.data_line = line.number + 1;
        break;
      }
    }
    Interpret();
    return header_;
  }

 private:
  [[noreturn]] void Fail(Keyword k, const std::string& what) const {
    FailAtLine(name_, line_of_[k], what);
  }

  void Require(Keyword k) const {
    if (line_of_[k] == 0) {
      FailAtLine(name_, line_of_[kData],
                 std::string("the header has no ") + kKeywordNames[k] + " line");
    }
  }

  std::string_view Single(Keyword k) const {
    if (values_[k].size() != 1) {
      Fail(k, std::string(kKeywordNames[k]) + " needs one value, got " +
                  std::to_string(values_[k].size()));
    }
    return values_[k][0];
  }

  std::uint64_t UnsignedValue(Keyword k, std::uint64_t max) const {
    const std::string_view token = Single(k);
    std::uint64_t v = 0;
    if (internal::ParseUnsigned(token, &v) != NumberStatus::kOk) {
      Fail(k,
           std::string(kKeywordNames[k]) + " " + Quote(token) + " is not a non-negative integer");
    }
    if (v > max) {
      Fail(k, std::string(kKeywordNames[k]) + " " + std::to_string(v) + " exceeds the limit of " +
                  std::to_string(max));
    }
    return v;
  }

  void Interpret() {
    if (line_of_[kVersion] != 0) {
      const std::string_view v = Single(kVersion);
      if (v != ".7" && v != "0.7" && v != ".6" && v != "0.6" && v != ".5" && v != "0.5") {
        Fail(kVersion, "unsupported VERSION " + Quote(v) + " (expected .5, .6 or .7)");
      }
    }
    for (Keyword k : {kFields, kSize, kType, kWidth, kHeight, kPoints}) Require(k);
    InterpretFields();
    header_.width = UnsignedValue(kWidth, std::numeric_limits<std::uint32_t>::max());
    header_.height = UnsignedValue(kHeight, std::numeric_limits<std::uint32_t>::max());
    header_.points = UnsignedValue(kPoints, kMaxCloudPoints);
    if (header_.width * header_.height != header_.points) {
      Fail(kPoints, "POINTS " + std::to_string(header_.points) + " but WIDTH * HEIGHT = " +
                        std::to_string(header_.width) + " * " + std::to_string(header_.height) +
                        " = " + std::to_string(header_.width * header_.height));
    }
    if (line_of_[kViewpoint] != 0) InterpretViewpoint();
    const std::string_view data = Single(kData);
    if (EqualsIgnoreCase(data, "ascii")) {
      header_.data = PcdData::kAscii;
    } else if (EqualsIgnoreCase(data, "binary")) {
      header_.data = PcdData::kBinary;
    } else if (EqualsIgnoreCase(data, "binary_compressed")) {
      header_.data = PcdData::kBinaryCompressed;
    } else {
      Fail(kData, "unknown DATA " + Quote(data) + " (expected ascii, binary or binary_compressed)");
    }
  }

  void InterpretFields() {
    const std::vector<std::string_view>& names = values_[kFields];
    if (names.empty()) Fail(kFields, "FIELDS lists no field");
    if (names.size() > kMaxCloudFields) {
      Fail(kFields, std::to_string(names.size()) + " fields exceed the limit of " +
                        std::to_string(kMaxCloudFields));
    }
    for (Keyword k : {kSize, kType, kCount}) {
      if (k == kCount && line_of_[kCount] == 0) continue;
      if (values_[k].size() != names.size()) {
        Fail(k, std::string(kKeywordNames[k]) + " has " + std::to_string(values_[k].size()) +
                    " values for " + std::to_string(names.size()) + " FIELDS");
      }
    }
    std::uint64_t offset = 0;
    std::uint64_t values = 0;
    for (std::size_t i = 0; i < names.size(); ++i) {
      PcdField field;
      field.info.name = std::string(names[i]);
      std::uint64_t size = 0;
      if (internal::ParseUnsigned(values_[kSize][i], &size) != NumberStatus::kOk) {
        Fail(kSize, "SIZE " + Quote(values_[kSize][i]) + " of field " + Quote(names[i]) +
                        " is not an integer");
      }
      const std::string_view type = values_[kType][i];
      if (type.size() != 1 || (type[0] != 'F' && type[0] != 'I' && type[0] != 'U')) {
        Fail(kType, "TYPE " + Quote(type) + " of field " + Quote(names[i]) + " is not F, I or U");
      }
      const std::optional<Scalar> scalar = internal::ScalarFromPcd(type[0], size);
      if (!scalar) {
        Fail(kSize, "field " + Quote(names[i]) + " has TYPE " + std::string(type) + " with SIZE " +
                        std::to_string(size) + " (F needs 4 or 8, I and U need 1, 2, 4 or 8)");
      }
      std::uint64_t count = 1;
      if (line_of_[kCount] != 0) {
        const std::string_view token = values_[kCount][i];
        if (internal::ParseUnsigned(token, &count) != NumberStatus::kOk || count == 0 ||
            count > kMaxFieldCount) {
          Fail(kCount, "COUNT " + Quote(token) + " of field " + Quote(names[i]) +
                           " is not an integer in [1, " + std::to_string(kMaxFieldCount) + "]");
        }
      }
      field.scalar = *scalar;
      field.info.type = type[0];
      field.info.size_bytes = static_cast<int>(size);
      field.info.count = static_cast<int>(count);
      field.bytes = size * count;
      field.offset = offset;
      field.first_value = values;
      offset += field.bytes;
      values += count;
      header_.fields.push_back(std::move(field));
    }
    header_.point_bytes = offset;
    header_.values_per_point = values;
    header_.x = FindCoordinate("x");
    header_.y = FindCoordinate("y");
    header_.z = FindCoordinate("z");
    for (std::size_t i = 0; i < header_.fields.size(); ++i) {
      const FieldInfo& f = header_.fields[i].info;
      if ((f.name == "rgb" || f.name == "rgba") && f.size_bytes == 4 && f.count == 1) {
        header_.colour = static_cast<int>(i);
        break;
      }
    }
  }

  int FindCoordinate(const char* axis) const {
    int found = -1;
    for (std::size_t i = 0; i < header_.fields.size(); ++i) {
      if (header_.fields[i].info.name != axis) continue;
      if (found >= 0) Fail(kFields, std::string("field ") + axis + " appears twice");
      found = static_cast<int>(i);
    }
    if (found < 0) Fail(kFields, std::string("no field ") + axis + " (FIELDS must include x y z)");
    if (header_.fields[static_cast<std::size_t>(found)].info.count != 1) {
      Fail(kCount, std::string("field ") + axis + " has COUNT " +
                       std::to_string(header_.fields[static_cast<std::size_t>(found)].info.count) +
                       " (must be 1)");
    }
    return found;
  }

  void InterpretViewpoint() {
    const std::vector<std::string_view>& v = values_[kViewpoint];
    if (v.size() != 7) {
      Fail(kViewpoint,
           "VIEWPOINT needs 7 values (tx ty tz qw qx qy qz), got " + std::to_string(v.size()));
    }
    for (std::size_t i = 0; i < 7; ++i) {
      if (internal::ParseFiniteDouble(v[i], &header_.viewpoint[i]) != NumberStatus::kOk) {
        Fail(kViewpoint, "VIEWPOINT value " + Quote(v[i]) + " is not a finite number");
      }
    }
    const double norm = std::sqrt(
        header_.viewpoint[3] * header_.viewpoint[3] + header_.viewpoint[4] * header_.viewpoint[4] +
        header_.viewpoint[5] * header_.viewpoint[5] + header_.viewpoint[6] * header_.viewpoint[6]);
    if (!(norm > 1e-6) || !std::isfinite(norm)) {
      Fail(kViewpoint, "VIEWPOINT orientation quaternion has norm " + internal::ToText(norm) +
                           " (must be nonzero)");
    }
    header_.has_viewpoint = true;
  }

  std::string_view text_;
  std::string_view name_;
  std::vector<std::string_view> tokens_;
  std::array<std::vector<std::string_view>, kKeywordCount> values_;
  std::array<std::size_t, kKeywordCount> line_of_{};
  PcdHeader header_;
};

float* Coordinates(PointCloud& cloud, int axis) { return cloud.points.data()->data() + axis; }

/// Decodes the x, y, z and colour columns of point-by-point binary data: field f of point i is
/// at base + f.offset + i * point_bytes; `base` is at byte `base_offset` of the file.
void DecodePointByPoint(const PcdHeader& h, const std::byte* base, std::size_t base_offset,
                        std::string_view name, PointCloud& cloud) {
  const std::uint64_t stride = h.point_bytes;
  const std::size_t n = static_cast<std::size_t>(h.points);
  if (n == 0) return;
  const bool swap = internal::NeedsSwap(false);
  const std::array<int, 3> axes = {h.x, h.y, h.z};
  for (int axis = 0; axis < 3; ++axis) {
    const PcdField& f = h.fields[static_cast<std::size_t>(axes[static_cast<std::size_t>(axis)])];
    const std::size_t bad = internal::DecodeToFloat(f.scalar, swap, base + f.offset, stride, n,
                                                    Coordinates(cloud, axis), 3);
    if (bad < n) {
      FailAtByte(name, base_offset + f.offset + bad * stride,
                 "field " + f.info.name + " of point " + std::to_string(bad) +
                     " is beyond the float range");
    }
  }
  if (h.colour >= 0) {
    const PcdField& f = h.fields[static_cast<std::size_t>(h.colour)];
    cloud.rgba.resize(n);
    internal::DecodeBits32(swap, base + f.offset, stride, n, cloud.rgba.data());
  }
}

void ReadBinary(const PcdHeader& h, std::span<const std::byte> data, std::string_view name,
                PointCloud& cloud) {
  const std::uint64_t available = data.size() - h.data_offset;
  const std::uint64_t needed = h.points * h.point_bytes;
  if (needed > available) {
    FailAtByte(name, data.size(),
               "binary data ends after " + std::to_string(available) +
                   " bytes; the header declares " + std::to_string(h.points) + " points of " +
                   std::to_string(h.point_bytes) + " bytes = " + std::to_string(needed) + " bytes");
  }
  cloud.points.resize(static_cast<std::size_t>(h.points));
  DecodePointByPoint(h, data.data() + h.data_offset, h.data_offset, name, cloud);
}

void ReadBinaryCompressed(const PcdHeader& h, std::span<const std::byte> data,
                          std::string_view name, PointCloud& cloud) {
  const std::uint64_t available = data.size() - h.data_offset;
  if (available < 8) {
    FailAtByte(name, data.size(),
               "binary_compressed data needs 8 bytes of sizes, the file has " +
                   std::to_string(available) + " after DATA");
  }
  const bool swap = internal::NeedsSwap(false);
  std::uint32_t sizes[2];
  internal::DecodeBits32(swap, data.data() + h.data_offset, 4, 2, sizes);
  const std::uint64_t compressed = sizes[0];
  const std::uint64_t uncompressed = sizes[1];
  const std::uint64_t needed = h.points * h.point_bytes;
  if (uncompressed != needed) {
    FailAtByte(name, h.data_offset + 4,
               "uncompressed size " + std::to_string(uncompressed) + " but the header declares " +
                   std::to_string(h.points) + " points of " + std::to_string(h.point_bytes) +
                   " bytes = " + std::to_string(needed) + " bytes");
  }
  if (compressed > available - 8) {
    FailAtByte(name, h.data_offset,
               "compressed size " + std::to_string(compressed) + " but only " +
                   std::to_string(available - 8) + " bytes follow");
  }
  if (uncompressed > compressed * kLzfMaxExpansion) {
    FailAtByte(name, h.data_offset,
               "LZF cannot expand " + std::to_string(compressed) + " bytes to " +
                   std::to_string(uncompressed) + " (at most 88 times)");
  }
  internal::ByteBuffer raw(static_cast<std::size_t>(uncompressed));
  const std::size_t block = h.data_offset + 8;
  try {
    LzfDecompress(data.subspan(block, static_cast<std::size_t>(compressed)), raw.span());
  } catch (const ParseError& e) {
    FailAtByte(name, block, e.what());
  }
  cloud.points.resize(static_cast<std::size_t>(h.points));
  // Field by field: field f of point i is at points * offset_f + i * bytes_f. The stride differs
  // per field, so decode each column separately.
  const std::size_t n = static_cast<std::size_t>(h.points);
  if (n == 0) return;
  const std::array<int, 3> axes = {h.x, h.y, h.z};
  for (int axis = 0; axis < 3; ++axis) {
    const PcdField& f = h.fields[static_cast<std::size_t>(axes[static_cast<std::size_t>(axis)])];
    const std::size_t start = static_cast<std::size_t>(h.points * f.offset);
    const std::size_t bad = internal::DecodeToFloat(f.scalar, swap, raw.data() + start, f.bytes, n,
                                                    Coordinates(cloud, axis), 3);
    if (bad < n) {
      FailAtByte(name, block,
                 "field " + f.info.name + " of point " + std::to_string(bad) +
                     " is beyond the float range (decompressed byte " +
                     std::to_string(start + bad * f.bytes) + ")");
    }
  }
  if (h.colour >= 0) {
    const PcdField& f = h.fields[static_cast<std::size_t>(h.colour)];
    cloud.rgba.resize(n);
    internal::DecodeBits32(swap, raw.data() + h.points * f.offset, 4, n, cloud.rgba.data());
  }
}

void ReadAscii(const PcdHeader& h, std::span<const std::byte> data, std::string_view name,
               PointCloud& cloud) {
  const std::string_view text = internal::AsText(data);
  internal::LineCursor cursor(text, h.data_offset, h.data_line);
  internal::TextLine line;
  std::vector<std::string_view> tokens;
  // Each point takes at least 2 bytes per value (a digit and a separator): bound the reservation.
  const std::uint64_t fit = (data.size() - h.data_offset) / (2 * h.values_per_point) + 1;
  cloud.points.reserve(static_cast<std::size_t>(std::min(h.points, fit)));
  if (h.colour >= 0) cloud.rgba.reserve(cloud.points.capacity());
  const PcdField& fx = h.fields[static_cast<std::size_t>(h.x)];
  const PcdField& fy = h.fields[static_cast<std::size_t>(h.y)];
  const PcdField& fz = h.fields[static_cast<std::size_t>(h.z)];
  while (cloud.points.size() < h.points) {
    if (!cursor.Next(&line)) {
      FailAtLine(name, cursor.next_number() - 1,
                 "ascii data ends after " + std::to_string(cloud.points.size()) +
                     " points; the header declares " + std::to_string(h.points));
    }
    internal::SplitTokens(line.text, &tokens);
    if (tokens.empty()) continue;
    if (tokens.size() != h.values_per_point) {
      FailAtLine(name, line.number,
                 std::to_string(tokens.size()) + " values, expected " +
                     std::to_string(h.values_per_point) + " (the fields' COUNTs)");
    }
    for (std::size_t i = 0; i < h.fields.size(); ++i) {
      const PcdField& f = h.fields[i];
      const int index = static_cast<int>(i);
      if (index == h.x || index == h.y || index == h.z || index == h.colour) continue;  // Below.
      for (std::uint64_t c = 0; c < static_cast<std::uint64_t>(f.info.count); ++c) {
        const std::string_view token = tokens[static_cast<std::size_t>(f.first_value + c)];
        if (internal::CheckToken(token, f.scalar) != NumberStatus::kOk) {
          FailAtLine(name, line.number,
                     "field " + f.info.name + " value " + Quote(token) + " is not a " +
                         TypeName(f.info) + " number (or is out of its range)");
        }
      }
    }
    Eigen::Vector3f p;
    const std::array<const PcdField*, 3> axes = {&fx, &fy, &fz};
    for (int axis = 0; axis < 3; ++axis) {
      const PcdField& f = *axes[static_cast<std::size_t>(axis)];
      const std::string_view token = tokens[static_cast<std::size_t>(f.first_value)];
      if (internal::ParseToFloat(token, f.scalar, &p(axis)) != NumberStatus::kOk) {
        FailAtLine(name, line.number,
                   "field " + f.info.name + " value " + Quote(token) + " is not a " +
                       TypeName(f.info) + " number that fits a float");
      }
    }
    cloud.points.push_back(p);
    if (h.colour >= 0) {
      const PcdField& f = h.fields[static_cast<std::size_t>(h.colour)];
      const std::string_view token = tokens[static_cast<std::size_t>(f.first_value)];
      std::uint32_t bits = 0;
      if (internal::ParseBits32(token, f.scalar, &bits) != NumberStatus::kOk) {
        FailAtLine(name, line.number, "colour value " + Quote(token) + " is not a 32-bit value");
      }
      cloud.rgba.push_back(bits);
    }
  }
}

}  // namespace

PointCloud ReadPcd(std::span<const std::byte> data, std::string_view name) {
  if (data.size() > kMaxCloudFileBytes) {
    throw ParseError(std::string(name) + ": " + std::to_string(data.size()) +
                     " bytes is larger than the limit of " + std::to_string(kMaxCloudFileBytes));
  }
  const PcdHeader h = HeaderParser(internal::AsText(data), name).Parse();
  PointCloud cloud;
  for (const PcdField& f : h.fields) cloud.fields.push_back(f.info);
  if (h.points == 0) {
    cloud.width = 0;
    cloud.height = 1;
  } else {
    cloud.width = static_cast<std::uint32_t>(h.width);
    cloud.height = static_cast<std::uint32_t>(h.height);
  }
  if (h.has_viewpoint) {
    const std::array<double, 7>& v = h.viewpoint;
    cloud.has_viewpoint = true;
    cloud.sensor_origin = Eigen::Vector3d(v[0], v[1], v[2]);
    Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
    // Normalize unless already unit to rounding, so that written viewpoints read back exactly.
    if (std::abs(q.squaredNorm() - 1.0) > 1e-12) q.normalize();
    cloud.sensor_orientation = q;
  }
  switch (h.data) {
    case PcdData::kAscii:
      ReadAscii(h, data, name, cloud);
      break;
    case PcdData::kBinary:
      ReadBinary(h, data, name, cloud);
      break;
    case PcdData::kBinaryCompressed:
      ReadBinaryCompressed(h, data, name, cloud);
      break;
  }
  return cloud;
}

PointCloud ReadPcd(const std::filesystem::path& path) {
  const internal::ByteBuffer bytes = internal::ReadFileBytes(path);
  return ReadPcd(bytes.span(), path.string());
}

std::vector<std::byte> EncodePcd(const PointCloud& cloud) {
  ValidatePointCloud(cloud);
  const bool colour = cloud.HasColour();
  std::string header = "# .PCD v0.7 - Point Cloud Data file format (written by foothold)\n";
  header += "VERSION 0.7\n";
  header += colour ? "FIELDS x y z rgba\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
                   : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  header += "WIDTH " + std::to_string(cloud.width) + "\n";
  header += "HEIGHT " + std::to_string(cloud.height) + "\n";
  header += "VIEWPOINT";
  const Eigen::Quaterniond& q = cloud.sensor_orientation;
  for (double v : {cloud.sensor_origin.x(), cloud.sensor_origin.y(), cloud.sensor_origin.z(), q.w(),
                   q.x(), q.y(), q.z()}) {
    header += ' ';
    internal::AppendNumber(&header, v);
  }
  header += "\nPOINTS " + std::to_string(cloud.points.size()) + "\nDATA binary\n";

  std::vector<std::byte> out;
  const std::size_t point_bytes = colour ? 16 : 12;
  const std::size_t n = cloud.points.size();
  out.resize(header.size() + point_bytes * n);
  std::memcpy(out.data(), header.data(), header.size());
  std::byte* dst = out.data() + header.size();
  static_assert(sizeof(Eigen::Vector3f) == 12, "Vector3f must be three packed floats");
  if (!colour && n > 0) {
    std::memcpy(dst, cloud.points.data(), 12 * n);
  } else {
    for (std::size_t i = 0; i < n; ++i, dst += 16) {
      std::memcpy(dst, cloud.points[i].data(), 12);
      std::memcpy(dst + 12, &cloud.rgba[i], 4);
    }
  }
  if (internal::NeedsSwap(false)) {  // Big-endian host: PCD data is written little-endian.
    for (std::byte* p = out.data() + header.size(); p < out.data() + out.size(); p += 4) {
      std::swap(p[0], p[3]);
      std::swap(p[1], p[2]);
    }
  }
  return out;
}

void WritePcd(const PointCloud& cloud, const std::filesystem::path& path) {
  internal::WriteFileBytes(path, EncodePcd(cloud));
}

}  // namespace foothold
