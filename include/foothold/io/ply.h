// Reading and writing PLY point clouds (the vertex element of a PLY file).
//
// Reading accepts format ascii, binary_little_endian and binary_big_endian 1.0. The element
// named "vertex" must have scalar properties x, y and z of any type (float and double usual),
// in any order; they are converted to float (float copied bit for bit). uchar properties red,
// green, blue (and alpha) fill PointCloud::rgba; other vertex properties, list properties
// included, are skipped but listed in PointCloud::fields (a list with count 0). Elements before
// the vertex element are skipped; elements after it are not read. `obj_info num_cols W` and
// `obj_info num_rows H` (as PCL writes them) make the cloud organized when W * H equals the
// vertex count and H > 1. A PLY file has no viewpoint: has_viewpoint is false.
// The limits of io/read_limits.h apply.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include "foothold/cloud/point_cloud.h"

namespace foothold {

/// The three PLY encodings (binary ones store values in the named byte order).
enum class PlyFormat { kBinaryLittleEndian, kBinaryBigEndian, kAscii };

/// Reads the PLY file at `path`.
/// @throws foothold::ParseError naming the file and the line (header, ascii data) or byte offset
///     (binary data): a missing or unreadable file, no "ply" magic, an unknown format or type, a
///     malformed element or property line, no vertex element or no x/y/z, a bad number or one
///     beyond the float range, data shorter than declared, or a limit of io/read_limits.h.
PointCloud ReadPly(const std::filesystem::path& path);

/// Reads PLY data held in memory; `name` names the source in error messages.
/// @throws foothold::ParseError as ReadPly(path) does.
PointCloud ReadPly(std::span<const std::byte> data, std::string_view name);

/// Encodes a cloud as a PLY file: element vertex with float x y z, plus uchar red green blue
/// alpha when the cloud has colour; organized clouds get obj_info num_cols / num_rows. The
/// viewpoint is not stored. Binary formats copy the points bit for bit; ascii writes the shortest
/// text that reads back to the same float (NaN reads back as a NaN, not its payload).
/// @throws std::invalid_argument if the cloud breaks ValidatePointCloud.
std::vector<std::byte> EncodePly(const PointCloud& cloud,
                                 PlyFormat format = PlyFormat::kBinaryLittleEndian);

/// Writes EncodePly(cloud, format) to `path`.
/// @throws std::invalid_argument as EncodePly does; std::runtime_error naming the file if it
///     cannot be written.
void WritePly(const PointCloud& cloud, const std::filesystem::path& path,
              PlyFormat format = PlyFormat::kBinaryLittleEndian);

}  // namespace foothold
