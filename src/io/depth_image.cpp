#include "foothold/io/depth_image.h"

#include <png.h>

#include <bit>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

#include "foothold/common/error.h"
#include "foothold/io/read_limits.h"
#include "io/file_bytes.h"

namespace foothold {
namespace {

/// Deflate expands at most about 1032 times; a PNG's pixel data cannot exceed this many times
/// the file's size (plus a margin), which bounds what a hostile header can make us allocate.
constexpr std::uint64_t kDeflateMaxExpansion = 1100;
constexpr std::uint64_t kDeflateMargin = std::uint64_t{1} << 16;

/// libpng reads from this; its error handler writes `message` and longjmps back.
struct PngSource {
  const std::byte* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
  char message[256] = {};
};

void ReadFromSource(png_structp png, png_bytep out, png_size_t n) {
  auto* src = static_cast<PngSource*>(png_get_io_ptr(png));
  if (n > src->size - src->pos) png_error(png, "the PNG data is truncated");
  if (n == 0) return;
  std::memcpy(out, src->data + src->pos, n);
  src->pos += n;
}

void OnPngError(png_structp png, png_const_charp message) {
  auto* src = static_cast<PngSource*>(png_get_error_ptr(png));
  std::snprintf(src->message, sizeof(src->message), "%s", message);
  std::longjmp(png_jmpbuf(png), 1);
}

void OnPngWarning(png_structp, png_const_charp) {}  // Library code never prints.

struct PngInfo {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int bit_depth = 0;
  int color_type = 0;
};

// The two functions below call libpng under setjmp. They hold only trivially destructible
// locals, and every C++ object they touch is owned by the caller, so a longjmp out of libpng
// skips no destructor.

bool ReadPngInfo(png_structp png, png_infop info, PngInfo* out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  png_get_IHDR(png, info, &out->width, &out->height, &out->bit_depth, &out->color_type, nullptr,
               nullptr, nullptr);
  return true;
}

bool ReadPngRows(png_structp png, png_infop info, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  if (std::endian::native == std::endian::little) png_set_swap(png);  // PNG is big-endian.
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

/// Owns the libpng read structs.
class PngReader {
 public:
  explicit PngReader(PngSource* source) {
    png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, source, OnPngError, OnPngWarning);
    if (png_ != nullptr) info_ = png_create_info_struct(png_);
    if (png_ != nullptr) png_set_read_fn(png_, source, ReadFromSource);
  }
  ~PngReader() { png_destroy_read_struct(&png_, info_ != nullptr ? &info_ : nullptr, nullptr); }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;

  bool ok() const { return png_ != nullptr && info_ != nullptr; }
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

std::string ColorTypeName(int color_type) {
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY:
      return "grayscale";
    case PNG_COLOR_TYPE_GRAY_ALPHA:
      return "grayscale with alpha";
    case PNG_COLOR_TYPE_RGB:
      return "RGB";
    case PNG_COLOR_TYPE_RGB_ALPHA:
      return "RGBA";
    case PNG_COLOR_TYPE_PALETTE:
      return "palette";
    default:
      return "colour type " + std::to_string(color_type);
  }
}

}  // namespace

DepthImage ReadDepthPng(std::span<const std::byte> data, std::string_view name) {
  const std::string source_name(name);
  constexpr std::size_t kSignatureBytes = 8;
  if (data.size() < kSignatureBytes ||
      png_sig_cmp(reinterpret_cast<png_const_bytep>(data.data()), 0, kSignatureBytes) != 0) {
    throw ParseError(source_name + ": byte 0: not a PNG file (no PNG signature)");
  }
  PngSource source;
  source.data = data.data();
  source.size = data.size();
  PngReader reader(&source);
  if (!reader.ok()) throw ParseError(source_name + ": cannot create a PNG reader");
  png_set_user_limits(reader.png(), 1u << 20, 1u << 20);

  PngInfo info;
  if (!ReadPngInfo(reader.png(), reader.info(), &info)) {
    throw ParseError(source_name + ": corrupt PNG header: " + source.message);
  }
  if (info.bit_depth != 16 || info.color_type != PNG_COLOR_TYPE_GRAY) {
    throw ParseError(source_name + ": a depth image must be a 16-bit grayscale PNG, this one is " +
                     std::to_string(info.bit_depth) + "-bit " + ColorTypeName(info.color_type));
  }
  const std::uint64_t pixels = std::uint64_t{info.width} * info.height;
  if (pixels > kMaxCloudPoints) {
    throw ParseError(source_name + ": " + std::to_string(info.width) + " x " +
                     std::to_string(info.height) + " pixels exceed the limit of " +
                     std::to_string(kMaxCloudPoints));
  }
  const std::uint64_t raw_bytes = (2 * std::uint64_t{info.width} + 1) * info.height;
  if (raw_bytes > kDeflateMaxExpansion * data.size() + kDeflateMargin) {
    throw ParseError(source_name + ": " + std::to_string(info.width) + " x " +
                     std::to_string(info.height) + " pixels cannot be stored in " +
                     std::to_string(data.size()) + " bytes (corrupt header)");
  }
  DepthImage image;
  image.width = info.width;
  image.height = info.height;
  image.depth.assign(static_cast<std::size_t>(pixels), 0);
  std::vector<png_bytep> rows(info.height);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    rows[r] = reinterpret_cast<png_bytep>(image.depth.data() + r * info.width);
  }
  if (!ReadPngRows(reader.png(), reader.info(), rows.data())) {
    throw ParseError(source_name + ": corrupt PNG data: " + source.message);
  }
  return image;
}

DepthImage ReadDepthPng(const std::filesystem::path& path) {
  const internal::ByteBuffer bytes = internal::ReadFileBytes(path);
  return ReadDepthPng(bytes.span(), path.string());
}

PointCloud DepthImageToCloud(const DepthImage& image, const PinholeIntrinsics& intrinsics,
                             double units_per_meter) {
  intrinsics.Validate();
  RequireValue(std::isfinite(units_per_meter) && units_per_meter > 0, "units_per_meter",
               units_per_meter, "must be finite and > 0 (depth units per meter)");
  const std::uint64_t pixels = std::uint64_t{image.width} * image.height;
  RequireValue(image.depth.size() == pixels, "DepthImage.depth.size()", image.depth.size(),
               "must equal width * height = " + std::to_string(image.width) + " * " +
                   std::to_string(image.height));
  PointCloud cloud;
  cloud.fields = {FieldInfo{"x", 'F', 4, 1}, FieldInfo{"y", 'F', 4, 1}, FieldInfo{"z", 'F', 4, 1}};
  if (pixels == 0) return cloud;
  cloud.width = image.width;
  cloud.height = image.height;
  cloud.points.resize(static_cast<std::size_t>(pixels));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::uint32_t v = 0; v < image.height; ++v) {
    for (std::uint32_t u = 0; u < image.width; ++u) {
      const std::size_t i = std::size_t{v} * image.width + u;
      const std::uint16_t d = image.depth[i];
      if (d == 0 || d == kSaturatedDepth) {
        cloud.points[i] = Eigen::Vector3f(nan, nan, nan);
        continue;
      }
      const double z = d / units_per_meter;
      cloud.points[i] = Eigen::Vector3f(static_cast<float>((u - intrinsics.cx) * z / intrinsics.fx),
                                        static_cast<float>((v - intrinsics.cy) * z / intrinsics.fy),
                                        static_cast<float>(z));
    }
  }
  return cloud;
}

}  // namespace foothold
