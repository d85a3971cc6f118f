// Sensor poses for a sequence of clouds: the files that datasets ship them in, read into X_WS
// (the pose of the sensor frame S in the world W: p_W = R_WS p_S + t_WS).
//  - TUM RGB-D trajectories (groundtruth.txt and the output of most SLAM systems): one pose a
//    line, `timestamp tx ty tz qx qy qz qw` (seconds, metres, unit quaternion of R_WS), '#'
//    comments and blank lines skipped.
//  - 4x4 camera-to-world matrices, one file a frame (7-Scenes, 3DMatch, tsdf-fusion:
//    `frame-000150.pose.txt` beside `frame-000150.depth.png`): four rows of four numbers.
// Rotations from a file are rounded (float precision, or a quaternion of a few digits), so each
// is replaced by the nearest rotation matrix (polar decomposition by SVD); one further than
// kMaxRotationError from every rotation is an error, not a pose.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "foothold/geometry/pose.h"

namespace foothold {

/// The largest |R^T R - I| (max entry) a file's rotation may have; beyond it the matrix is not a
/// rounded rotation. 7-Scenes' float matrices reach about 3e-4 (det R = 0.9998).
inline constexpr double kMaxRotationError = 1e-2;

/// One line of a trajectory: when (s) and where (X_WS).
struct StampedPose {
  double time_s = 0.0;
  Pose X_WS;
};

/// Reads a TUM RGB-D trajectory. The quaternion is normalized (its norm must be in [0.5, 2]).
/// @throws foothold::ParseError naming the file and line: unreadable, a line without 8 finite
///     numbers, a quaternion far from unit length, or no pose at all.
std::vector<StampedPose> ReadTumTrajectory(const std::filesystem::path& path);
/// The same for text in memory; `name` names the source in messages.
std::vector<StampedPose> ParseTumTrajectory(std::string_view text, std::string_view name);

/// One TUM trajectory line for `pose`, "timestamp tx ty tz qx qy qz qw\n", each number in the
/// shortest form that reads back exactly (the quaternion of R_WS, w >= 0): ParseTumTrajectory
/// reads the time and translation back exactly and the rotation to rounding.
std::string TumTrajectoryLine(const StampedPose& pose);

/// Reads a 4x4 pose matrix file (rows of 4 numbers, spaces or tabs, CRLF allowed); the last row
/// must be 0 0 0 1 (to 1e-6) and the rotation within kMaxRotationError of a rotation.
/// @throws foothold::ParseError naming the file for anything else.
Pose ReadPoseMatrix(const std::filesystem::path& path);
/// The same for text in memory; `name` names the source in messages.
Pose ParsePoseMatrix(std::string_view text, std::string_view name);

/// The nearest rotation to R (the orthogonal polar factor, det +1).
/// @throws std::invalid_argument naming `field` if R is not finite or is further than
///     kMaxRotationError (max entry of |R^T R - I|) from a rotation, or det R <= 0.
Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& R, std::string_view field);

/// The time in a TUM-style file name: the stem (without extension), a decimal number of seconds
/// (`1305031102.160407.png` -> 1305031102.160407). Absent when the stem is not such a number.
std::optional<double> TimestampFromFileName(const std::filesystem::path& path);

/// The pose matrix file beside a frame of the 7-Scenes layout: the file name up to its first
/// '.', plus ".pose.txt" (`dir/frame-000150.depth.png` -> `dir/frame-000150.pose.txt`).
std::filesystem::path PoseMatrixPathFor(const std::filesystem::path& frame);

/// The index of the trajectory pose nearest in time to time_s, when it is within max_gap_s
/// (TUM's associate.py uses 0.02 s); ties take the earlier pose.
/// @throws std::invalid_argument if time_s is not finite or max_gap_s is not finite and >= 0.
std::optional<std::size_t> NearestPoseInTime(std::span<const StampedPose> trajectory, double time_s,
                                             double max_gap_s);

/// How the poses of a trajectory are given to a sequence of frames.
enum class PoseMatch {
  kAuto,   ///< kTime when every frame's file name holds a timestamp, else kOrder.
  kOrder,  ///< The i-th pose to the i-th frame; the counts must be equal.
  kTime,   ///< The pose nearest the timestamp of the frame's file name, within max_gap_s.
};
/// "auto", "order" or "time".
std::string_view ToString(PoseMatch match);
/// @throws std::invalid_argument naming `field` for an unknown name.
PoseMatch PoseMatchFromString(std::string_view name, std::string_view field = "pose_match");

/// The pose X_WS of each frame from `trajectory` (see PoseMatch); `trajectory_name` names it in
/// messages.
/// @throws foothold::ParseError naming the frame (or the counts, for kOrder) when a frame gets no
///     pose; std::invalid_argument if max_gap_s is not finite and >= 0.
std::vector<Pose> PosesForFrames(std::span<const StampedPose> trajectory,
                                 const std::vector<std::filesystem::path>& frames, PoseMatch match,
                                 double max_gap_s, std::string_view trajectory_name);

}  // namespace foothold
