// Reading and writing PCD files (PCL's Point Cloud Data format, versions .5 to .7).
//
// Reading accepts DATA ascii, binary and binary_compressed (LZF, see io/lzf.h; the decompressed
// data is stored field by field: all x, then all y, ...). Any FIELDS with TYPE F (SIZE 4, 8),
// I or U (SIZE 1, 2, 4, 8) and any COUNT are accepted; x, y and z must be present with COUNT 1
// and are converted to float (F4 copied bit for bit, so NaN invalid points stay NaN). A 4-byte
// `rgb` or `rgba` field fills PointCloud::rgba; other fields are skipped but listed in
// PointCloud::fields. WIDTH x HEIGHT organization is kept (HEIGHT > 1: organized).
// VIEWPOINT tx ty tz qw qx qy qz gives sensor_origin and sensor_orientation (normalized) and sets
// has_viewpoint. Bytes after the binary data are ignored, as are lines after the last ascii point.
// Binary data are read in the little-endian byte order of the machines that write them.
//
// Strictness: header keywords are VERSION, FIELDS (or COLUMNS), SIZE, TYPE, COUNT, WIDTH, HEIGHT,
// VIEWPOINT, POINTS and DATA, each at most once; '#' lines are comments; any other keyword is an
// error. FIELDS, SIZE, TYPE, WIDTH, HEIGHT, POINTS and DATA are required; POINTS must equal
// WIDTH * HEIGHT. The limits of io/read_limits.h apply.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include "foothold/cloud/point_cloud.h"

namespace foothold {

/// Reads the PCD file at `path`.
/// @throws foothold::ParseError naming the file and the line (header, ascii data) or byte offset
///     (binary data) of the problem: a missing or unreadable file, an unknown or repeated keyword,
///     a bad number, an unsupported TYPE/SIZE, missing x/y/z, POINTS != WIDTH * HEIGHT, data
///     shorter than declared, a corrupt LZF block, a value beyond the float range, or a limit of
///     io/read_limits.h exceeded.
PointCloud ReadPcd(const std::filesystem::path& path);

/// Reads PCD data held in memory; `name` names the source in error messages.
/// @throws foothold::ParseError as ReadPcd(path) does.
PointCloud ReadPcd(std::span<const std::byte> data, std::string_view name);

/// Encodes a cloud as a PCD v0.7 file with DATA binary: FIELDS x y z (F4), plus rgba (U4) when
/// the cloud has colour; WIDTH and HEIGHT as in the cloud (organization kept, NaN points kept);
/// VIEWPOINT always written (identity when the cloud has none, so reading it back sets
/// has_viewpoint). Points are copied bit for bit.
/// @throws std::invalid_argument if the cloud breaks ValidatePointCloud.
std::vector<std::byte> EncodePcd(const PointCloud& cloud);

/// Writes EncodePcd(cloud) to `path`.
/// @throws std::invalid_argument as EncodePcd does; std::runtime_error naming the file if it
///     cannot be written.
void WritePcd(const PointCloud& cloud, const std::filesystem::path& path);

}  // namespace foothold
