#include "foothold/io/ply.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "foothold/common/error.h"
#include "foothold/io/read_limits.h"
#include "io/file_bytes.h"
#include "io/number_text.h"
#include "io/scalar_codec.h"
#include "io/text_scan.h"

namespace foothold {
namespace {

using internal::FailAtByte;
using internal::FailAtLine;
using internal::NumberStatus;
using internal::Quote;
using internal::Scalar;

struct PlyProperty {
  std::string name;
  bool is_list = false;
  Scalar scalar = Scalar::kF32;       ///< The value type (the item type of a list).
  Scalar count_scalar = Scalar::kU8;  ///< The type of a list's length.
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;
  std::vector<PlyProperty> properties;

  bool HasList() const {
    return std::any_of(properties.begin(), properties.end(),
                       [](const PlyProperty& p) { return p.is_list; });
  }
  /// Bytes of one instance without lists; with lists, the bytes of its scalars and list counts
  /// (the least one instance can take).
  std::uint64_t MinBytes() const {
    std::uint64_t bytes = 0;
    for (const PlyProperty& p : properties) {
      bytes +=
          static_cast<std::uint64_t>(internal::ScalarSize(p.is_list ? p.count_scalar : p.scalar));
    }
    return bytes;
  }
};

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;
  std::size_t data_line = 0;
  std::size_t end_line = 0;
  std::optional<std::uint64_t> num_cols;
  std::optional<std::uint64_t> num_rows;
};

Scalar ScalarOrFail(std::string_view token, std::string_view name, std::size_t line) {
  const std::optional<Scalar> s = internal::ScalarFromPlyName(token);
  if (!s) FailAtLine(name, line, "unknown property type " + Quote(token));
  return *s;
}

PlyHeader ParseHeader(std::string_view text, std::string_view name) {
  const std::string_view header_text = text.substr(0, std::min(text.size(), kMaxHeaderBytes));
  internal::LineCursor cursor(header_text, 0, 1);
  internal::TextLine line;
  std::vector<std::string_view> tokens;
  if (!cursor.Next(&line) || line.text != "ply") {
    FailAtLine(name, 1, "not a PLY file (line 1 is not 'ply')");
  }
  PlyHeader h;
  bool have_format = false;
  while (true) {
    if (!cursor.Next(&line)) {
      FailAtLine(name, cursor.next_number() - 1,
                 header_text.size() < text.size()
                     ? "no end_header in the first " + std::to_string(kMaxHeaderBytes) + " bytes"
                     : std::string("the file ends before end_header"));
    }
    internal::SplitTokens(line.text, &tokens);
    if (tokens.empty()) continue;
    const std::string_view keyword = tokens[0];
    if (keyword == "comment") continue;
    if (keyword == "end_header") {
      if (tokens.size() != 1) FailAtLine(name, line.number, "end_header takes no value");
      h.data_offset = cursor.offset();
      h.data_line = line.number + 1;
      h.end_line = line.number;
      break;
    }
    if (keyword == "format") {
      if (have_format) FailAtLine(name, line.number, "format repeated");
      if (tokens.size() != 3) FailAtLine(name, line.number, "format needs a type and a version");
      if (tokens[1] == "ascii") {
        h.format = PlyFormat::kAscii;
      } else if (tokens[1] == "binary_little_endian") {
        h.format = PlyFormat::kBinaryLittleEndian;
      } else if (tokens[1] == "binary_big_endian") {
        h.format = PlyFormat::kBinaryBigEndian;
      } else {
        FailAtLine(name, line.number, "unknown format " + Quote(tokens[1]));
      }
      if (tokens[2] != "1.0" && tokens[2] != "1") {
        FailAtLine(name, line.number,
                   "unsupported version " + Quote(tokens[2]) + " (expected 1.0)");
      }
      have_format = true;
    } else if (keyword == "obj_info") {
      // PCL's organization: "obj_info num_cols W", "obj_info num_rows H". Other info is free text.
      std::uint64_t v = 0;
      if (tokens.size() == 3 && internal::ParseUnsigned(tokens[2], &v) == NumberStatus::kOk) {
        if (tokens[1] == "num_cols") h.num_cols = v;
        if (tokens[1] == "num_rows") h.num_rows = v;
      }
    } else if (keyword == "element") {
      if (tokens.size() != 3) FailAtLine(name, line.number, "element needs a name and a count");
      if (h.elements.size() >= kMaxCloudFields) {
        FailAtLine(name, line.number,
                   "more than " + std::to_string(kMaxCloudFields) + " elements (the limit)");
      }
      PlyElement e;
      e.name = std::string(tokens[1]);
      e.line = line.number;
      if (internal::ParseUnsigned(tokens[2], &e.count) != NumberStatus::kOk) {
        FailAtLine(name, line.number, "element count " + Quote(tokens[2]) + " is not an integer");
      }
      h.elements.push_back(std::move(e));
    } else if (keyword == "property") {
      if (h.elements.empty()) FailAtLine(name, line.number, "property before any element");
      PlyElement& e = h.elements.back();
      if (e.properties.size() >= kMaxCloudFields) {
        FailAtLine(name, line.number,
                   "more than " + std::to_string(kMaxCloudFields) + " properties (the limit)");
      }
      PlyProperty p;
      if (tokens.size() == 3) {
        p.scalar = ScalarOrFail(tokens[1], name, line.number);
        p.name = std::string(tokens[2]);
      } else if (tokens.size() == 5 && tokens[1] == "list") {
        p.is_list = true;
        p.count_scalar = ScalarOrFail(tokens[2], name, line.number);
        if (!internal::IsInteger(p.count_scalar)) {
          FailAtLine(name, line.number,
                     "list count type " + Quote(tokens[2]) + " is not an integer");
        }
        p.scalar = ScalarOrFail(tokens[3], name, line.number);
        p.name = std::string(tokens[4]);
      } else {
        FailAtLine(name, line.number,
                   "property needs 'TYPE NAME' or 'list COUNT_TYPE ITEM_TYPE NAME'");
      }
      e.properties.push_back(std::move(p));
    } else {
      FailAtLine(name, line.number, "unknown header keyword " + Quote(keyword));
    }
  }
  if (!have_format) FailAtLine(name, h.end_line, "the header has no format line");
  return h;
}

/// Where the vertex properties foothold reads are.
struct VertexLayout {
  std::array<int, 3> xyz = {-1, -1, -1};
  std::array<int, 4> rgba = {-1, -1, -1, -1};  ///< red green blue alpha, or -1.
  bool colour = false;
};

VertexLayout FindVertexLayout(const PlyElement& v, std::string_view name) {
  VertexLayout layout;
  const std::array<const char*, 3> axes = {"x", "y", "z"};
  const std::array<const char*, 4> channels = {"red", "green", "blue", "alpha"};
  for (std::size_t i = 0; i < v.properties.size(); ++i) {
    const PlyProperty& p = v.properties[i];
    for (std::size_t a = 0; a < 3; ++a) {
      if (p.name != axes[a]) continue;
      if (layout.xyz[a] >= 0)
        FailAtLine(name, v.line, std::string("vertex property ") + axes[a] + " appears twice");
      if (p.is_list)
        FailAtLine(name, v.line, std::string("vertex property ") + axes[a] + " is a list");
      layout.xyz[a] = static_cast<int>(i);
    }
    for (std::size_t c = 0; c < 4; ++c) {
      if (p.name == channels[c] && !p.is_list && p.scalar == Scalar::kU8 && layout.rgba[c] < 0) {
        layout.rgba[c] = static_cast<int>(i);
      }
    }
  }
  for (std::size_t a = 0; a < 3; ++a) {
    if (layout.xyz[a] < 0) {
      FailAtLine(name, v.line, std::string("the vertex element has no property ") + axes[a]);
    }
  }
  layout.colour = layout.rgba[0] >= 0 && layout.rgba[1] >= 0 && layout.rgba[2] >= 0;
  return layout;
}

std::uint32_t PackColour(const std::array<std::uint32_t, 4>& c) {
  return (c[3] << 24) | (c[0] << 16) | (c[1] << 8) | c[2];
}

/// Binary data: a cursor over the bytes with checked advances.
class BinaryReader {
 public:
  BinaryReader(std::span<const std::byte> data, std::size_t offset, bool swap,
               std::string_view name)
      : data_(data), pos_(offset), swap_(swap), name_(name) {}

  std::size_t pos() const { return pos_; }
  std::uint64_t remaining() const { return data_.size() - pos_; }
  bool swap() const { return swap_; }
  const std::byte* here() const { return data_.data() + pos_; }

  /// Checks that `count` items of `bytes` each remain, then skips them; `what` names them in the
  /// error (a callable, so that no message is built on success).
  template <typename What>
  void Skip(std::uint64_t count, std::uint64_t bytes, const What& what) {
    if (bytes != 0 && count > remaining() / bytes) {
      FailAtByte(name_, pos_,
                 what() + ": " + std::to_string(count) + " x " + std::to_string(bytes) +
                     " bytes declared, " + std::to_string(remaining()) + " bytes remain");
    }
    pos_ += static_cast<std::size_t>(count * bytes);
  }

  /// Skips one instance of an element with lists; records the byte offset of each property.
  void SkipInstance(const PlyElement& e, std::vector<std::size_t>* offsets) {
    if (offsets != nullptr) offsets->clear();
    for (const PlyProperty& p : e.properties) {
      if (offsets != nullptr) offsets->push_back(pos_);
      const auto what = [&] { return "element " + e.name + " property " + p.name; };
      std::uint64_t n = 1;
      if (p.is_list) {
        const std::size_t at = pos_;
        Skip(1, static_cast<std::uint64_t>(internal::ScalarSize(p.count_scalar)), what);
        const std::optional<std::uint64_t> count =
            internal::DecodeCount(p.count_scalar, swap_, data_.data() + at);
        if (!count) FailAtByte(name_, at, what() + ": negative list length");
        n = *count;
      }
      Skip(n, static_cast<std::uint64_t>(internal::ScalarSize(p.scalar)), what);
    }
  }

 private:
  std::span<const std::byte> data_;
  std::size_t pos_;
  bool swap_;
  std::string_view name_;
};

void ReadBinaryVertices(const PlyHeader& h, std::size_t vertex, const VertexLayout& layout,
                        std::span<const std::byte> data, std::string_view name, PointCloud& cloud) {
  BinaryReader reader(data, h.data_offset,
                      internal::NeedsSwap(h.format == PlyFormat::kBinaryBigEndian), name);
  for (std::size_t e = 0; e < vertex; ++e) {
    const PlyElement& el = h.elements[e];
    if (!el.HasList()) {
      reader.Skip(el.count, el.MinBytes(), [&] { return "element " + el.name; });
    } else {
      for (std::uint64_t i = 0; i < el.count; ++i) reader.SkipInstance(el, nullptr);
    }
  }
  const PlyElement& v = h.elements[vertex];
  const std::size_t n = static_cast<std::size_t>(v.count);
  const std::uint64_t min_bytes = v.MinBytes();
  if (min_bytes != 0 && v.count > reader.remaining() / min_bytes) {
    FailAtByte(name, reader.pos(),
               "element vertex: " + std::to_string(v.count) + " x " + std::to_string(min_bytes) +
                   " bytes declared, " + std::to_string(reader.remaining()) + " bytes remain");
  }
  if (n == 0) return;
  cloud.points.resize(n);
  if (layout.colour) cloud.rgba.resize(n);
  float* xyz = cloud.points.data()->data();
  std::array<std::uint32_t, 4> colour = {0, 0, 0, 255};
  if (!v.HasList()) {
    // Fixed-size vertices: decode each coordinate as one strided column.
    std::vector<std::size_t> offsets;
    std::size_t offset = 0;
    for (const PlyProperty& p : v.properties) {
      offsets.push_back(offset);
      offset += static_cast<std::size_t>(internal::ScalarSize(p.scalar));
    }
    const std::byte* base = reader.here();
    for (int a = 0; a < 3; ++a) {
      const std::size_t prop = static_cast<std::size_t>(layout.xyz[static_cast<std::size_t>(a)]);
      const std::size_t bad = internal::DecodeToFloat(v.properties[prop].scalar, reader.swap(),
                                                      base + offsets[prop], offset, n, xyz + a, 3);
      if (bad < n) {
        FailAtByte(name, reader.pos() + bad * offset + offsets[prop],
                   "vertex " + std::to_string(bad) + " " + v.properties[prop].name +
                       " is beyond the float range");
      }
    }
    if (layout.colour) {
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t c = 0; c < 4; ++c) {
          if (layout.rgba[c] < 0) continue;
          colour[c] = static_cast<std::uint32_t>(
              base[i * offset + offsets[static_cast<std::size_t>(layout.rgba[c])]]);
        }
        cloud.rgba[i] = PackColour(colour);
      }
    }
    return;
  }
  // Vertices with list properties: walk them one by one.
  std::vector<std::size_t> offsets;
  for (std::size_t i = 0; i < n; ++i) {
    reader.SkipInstance(v, &offsets);
    for (int a = 0; a < 3; ++a) {
      const std::size_t prop = static_cast<std::size_t>(layout.xyz[static_cast<std::size_t>(a)]);
      const std::size_t at = offsets[prop];
      if (internal::DecodeToFloat(v.properties[prop].scalar, reader.swap(), data.data() + at, 0, 1,
                                  xyz + 3 * i + a, 1) == 0) {
        FailAtByte(name, at,
                   "vertex " + std::to_string(i) + " " + v.properties[prop].name +
                       " is beyond the float range");
      }
    }
    if (layout.colour) {
      for (std::size_t c = 0; c < 4; ++c) {
        if (layout.rgba[c] < 0) continue;
        colour[c] =
            static_cast<std::uint32_t>(data[offsets[static_cast<std::size_t>(layout.rgba[c])]]);
      }
      cloud.rgba[i] = PackColour(colour);
    }
  }
}

/// The next non-blank line of ascii data, or a ParseError saying what ended early.
void NextDataLine(internal::LineCursor& cursor, std::string_view name, const PlyElement& e,
                  std::uint64_t index, internal::TextLine* line,
                  std::vector<std::string_view>* tokens) {
  while (true) {
    if (!cursor.Next(line)) {
      FailAtLine(name, cursor.next_number() - 1,
                 "ascii data ends in element " + e.name + " after " + std::to_string(index) +
                     " of " + std::to_string(e.count) + " instances");
    }
    internal::SplitTokens(line->text, tokens);
    if (!tokens->empty()) return;
  }
}

void ReadAsciiVertices(const PlyHeader& h, std::size_t vertex, const VertexLayout& layout,
                       std::span<const std::byte> data, std::string_view name, PointCloud& cloud) {
  internal::LineCursor cursor(internal::AsText(data), h.data_offset, h.data_line);
  internal::TextLine line;
  std::vector<std::string_view> tokens;
  for (std::size_t e = 0; e < vertex; ++e) {
    const PlyElement& el = h.elements[e];
    if (el.properties.empty()) continue;
    for (std::uint64_t i = 0; i < el.count; ++i) NextDataLine(cursor, name, el, i, &line, &tokens);
  }
  const PlyElement& v = h.elements[vertex];
  const std::uint64_t fit = (data.size() - h.data_offset) / 2 + 1;
  cloud.points.reserve(static_cast<std::size_t>(std::min(v.count, fit)));
  if (layout.colour) cloud.rgba.reserve(cloud.points.capacity());
  std::vector<std::size_t> token_of(v.properties.size());
  std::array<std::uint32_t, 4> colour = {0, 0, 0, 255};
  for (std::uint64_t i = 0; i < v.count; ++i) {
    NextDataLine(cursor, name, v, i, &line, &tokens);
    std::size_t t = 0;
    for (std::size_t p = 0; p < v.properties.size(); ++p) {
      const PlyProperty& prop = v.properties[p];
      token_of[p] = t;
      if (t >= tokens.size()) {
        FailAtLine(name, line.number, "the line ends before vertex property " + prop.name);
      }
      if (!prop.is_list) {
        if (internal::CheckToken(tokens[t], prop.scalar) != NumberStatus::kOk) {
          FailAtLine(name, line.number,
                     "vertex property " + prop.name + " value " + Quote(tokens[t]) + " is not a " +
                         std::string(internal::PlyName(prop.scalar)) +
                         " number (or is out of range)");
        }
        ++t;
        continue;
      }
      std::uint64_t n = 0;
      if (internal::ParseUnsigned(tokens[t], &n) != NumberStatus::kOk) {
        FailAtLine(name, line.number,
                   "list length " + Quote(tokens[t]) + " of " + prop.name + " is not an integer");
      }
      ++t;
      if (n > tokens.size() - t) {
        FailAtLine(name, line.number,
                   "list " + prop.name + " declares " + std::to_string(n) +
                       " items, the line has " + std::to_string(tokens.size() - t));
      }
      for (std::uint64_t k = 0; k < n; ++k, ++t) {
        if (internal::CheckToken(tokens[t], prop.scalar) != NumberStatus::kOk) {
          FailAtLine(name, line.number,
                     "list " + prop.name + " item " + Quote(tokens[t]) + " is not a " +
                         std::string(internal::PlyName(prop.scalar)) + " number");
        }
      }
    }
    if (t != tokens.size()) {
      FailAtLine(name, line.number,
                 std::to_string(tokens.size()) + " values, the vertex properties take " +
                     std::to_string(t));
    }
    Eigen::Vector3f point;
    for (int a = 0; a < 3; ++a) {
      const std::size_t prop = static_cast<std::size_t>(layout.xyz[static_cast<std::size_t>(a)]);
      const std::string_view token = tokens[token_of[prop]];
      if (internal::ParseToFloat(token, v.properties[prop].scalar, &point(a)) !=
          NumberStatus::kOk) {
        FailAtLine(name, line.number,
                   "vertex property " + v.properties[prop].name + " value " + Quote(token) +
                       " is beyond the float range");
      }
    }
    cloud.points.push_back(point);
    if (layout.colour) {
      for (std::size_t c = 0; c < 4; ++c) {
        if (layout.rgba[c] < 0) continue;
        float f = 0;
        internal::ParseToFloat(tokens[token_of[static_cast<std::size_t>(layout.rgba[c])]],
                               Scalar::kU8, &f);  // Checked above.
        colour[c] = static_cast<std::uint32_t>(f);
      }
      cloud.rgba.push_back(PackColour(colour));
    }
  }
}

void AppendText(std::vector<std::byte>* out, std::string_view text) {
  const auto* b = reinterpret_cast<const std::byte*>(text.data());
  out->insert(out->end(), b, b + text.size());
}

}  // namespace

PointCloud ReadPly(std::span<const std::byte> data, std::string_view name) {
  if (data.size() > kMaxCloudFileBytes) {
    throw ParseError(std::string(name) + ": " + std::to_string(data.size()) +
                     " bytes is larger than the limit of " + std::to_string(kMaxCloudFileBytes));
  }
  const PlyHeader h = ParseHeader(internal::AsText(data), name);
  std::size_t vertex = h.elements.size();
  for (std::size_t e = 0; e < h.elements.size(); ++e) {
    if (h.elements[e].name == "vertex") {
      vertex = e;
      break;
    }
  }
  if (vertex == h.elements.size()) FailAtLine(name, h.end_line, "the header has no vertex element");
  const PlyElement& v = h.elements[vertex];
  if (v.count > kMaxCloudPoints) {
    FailAtLine(name, v.line,
               "vertex count " + std::to_string(v.count) + " exceeds the limit of " +
                   std::to_string(kMaxCloudPoints));
  }
  const VertexLayout layout = FindVertexLayout(v, name);
  PointCloud cloud;
  for (const PlyProperty& p : v.properties) {
    cloud.fields.push_back(FieldInfo{p.name, internal::ScalarTypeChar(p.scalar),
                                     internal::ScalarSize(p.scalar), p.is_list ? 0 : 1});
  }
  if (h.format == PlyFormat::kAscii) {
    ReadAsciiVertices(h, vertex, layout, data, name, cloud);
  } else {
    ReadBinaryVertices(h, vertex, layout, data, name, cloud);
  }
  const std::uint64_t n = cloud.points.size();
  const std::uint64_t max32 = std::numeric_limits<std::uint32_t>::max();
  if (h.num_cols && h.num_rows && *h.num_rows > 1 && *h.num_cols <= max32 && *h.num_rows <= max32 &&
      *h.num_cols * *h.num_rows == n) {
    cloud.width = static_cast<std::uint32_t>(*h.num_cols);
    cloud.height = static_cast<std::uint32_t>(*h.num_rows);
  } else {
    cloud.width = static_cast<std::uint32_t>(n);
    cloud.height = 1;
  }
  return cloud;
}

PointCloud ReadPly(const std::filesystem::path& path) {
  const internal::ByteBuffer bytes = internal::ReadFileBytes(path);
  return ReadPly(bytes.span(), path.string());
}

std::vector<std::byte> EncodePly(const PointCloud& cloud, PlyFormat format) {
  ValidatePointCloud(cloud);
  const bool colour = cloud.HasColour();
  std::string header = "ply\nformat ";
  header += format == PlyFormat::kAscii                ? "ascii"
            : format == PlyFormat::kBinaryLittleEndian ? "binary_little_endian"
                                                       : "binary_big_endian";
  header += " 1.0\ncomment written by foothold\n";
  if (cloud.IsOrganized()) {
    header += "obj_info num_cols " + std::to_string(cloud.width) + "\n";
    header += "obj_info num_rows " + std::to_string(cloud.height) + "\n";
  }
  header += "element vertex " + std::to_string(cloud.points.size()) + "\n";
  header += "property float x\nproperty float y\nproperty float z\n";
  if (colour) {
    header +=
        "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  }
  header += "end_header\n";
  std::vector<std::byte> out;
  AppendText(&out, header);
  const std::size_t n = cloud.points.size();
  if (format == PlyFormat::kAscii) {
    std::string line;
    for (std::size_t i = 0; i < n; ++i) {
      line.clear();
      for (int a = 0; a < 3; ++a) {
        if (a > 0) line += ' ';
        internal::AppendNumber(&line, cloud.points[i](a));
      }
      if (colour) {
        const std::uint32_t c = cloud.rgba[i];
        for (int shift : {16, 8, 0, 24}) line += " " + std::to_string((c >> shift) & 0xffu);
      }
      line += '\n';
      AppendText(&out, line);
    }
    return out;
  }
  const bool swap = internal::NeedsSwap(format == PlyFormat::kBinaryBigEndian);
  const std::size_t vertex_bytes = colour ? 16 : 12;
  const std::size_t start = out.size();
  out.resize(start + vertex_bytes * n);
  std::byte* dst = out.data() + start;
  if (!colour && n > 0) {
    std::memcpy(dst, cloud.points.data(), 12 * n);
  } else {
    for (std::size_t i = 0; i < n; ++i, dst += 16) {
      std::memcpy(dst, cloud.points[i].data(), 12);
      const std::uint32_t c = cloud.rgba[i];
      for (int k = 0; k < 4; ++k) {
        const int shift = k == 3 ? 24 : 16 - 8 * k;  // red green blue alpha
        dst[12 + k] = static_cast<std::byte>((c >> shift) & 0xffu);
      }
    }
  }
  if (swap) {
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) {
        std::byte* p = out.data() + start + i * vertex_bytes + 4 * a;
        std::swap(p[0], p[3]);
        std::swap(p[1], p[2]);
      }
    }
  }
  return out;
}

void WritePly(const PointCloud& cloud, const std::filesystem::path& path, PlyFormat format) {
  internal::WriteFileBytes(path, EncodePly(cloud, format));
}

}  // namespace foothold
