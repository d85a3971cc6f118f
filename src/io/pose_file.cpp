#include "foothold/io/pose_file.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "common/enum_text.h"
#include "foothold/common/error.h"
#include "io/file_bytes.h"
#include "io/text_scan.h"

namespace foothold {
namespace {

[[noreturn]] void Fail(std::string_view name, std::size_t line, const std::string& message) {
  throw ParseError(std::string(name) + ":" + std::to_string(line) + ": " + message);
}

// The numbers of a line, or the message of the first token that is not a finite number.
bool ParseNumbers(const std::vector<std::string_view>& tokens, std::vector<double>* values,
                  std::string* why) {
  values->clear();
  for (const std::string_view token : tokens) {
    double value = 0.0;
    if (internal::ParseFiniteDouble(token, &value) != internal::NumberStatus::kOk) {
      *why = "\"" + std::string(token) + "\" is not a finite number";
      return false;
    }
    values->push_back(value);
  }
  return true;
}

std::string_view Trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

}  // namespace

Eigen::Matrix3d NearestRotation(const Eigen::Matrix3d& R, std::string_view field) {
  RequireValue(R.allFinite(), field, "not finite", "must be a finite 3x3 matrix");
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  RequireValue(error <= kMaxRotationError, std::string(field) + " |R^T R - I|", error,
               "must be <= " + internal::ToText(kMaxRotationError) + " (a rotation, rounded)");
  RequireValue(R.determinant() > 0.0, std::string(field) + " det", R.determinant(),
               "must be > 0 (a rotation, not a reflection)");
  // R = U S V^T; the orthogonal polar factor U V^T is the rotation nearest R in the Frobenius
  // norm (det > 0 and S near I here, so no sign fix is needed).
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

std::vector<StampedPose> ParseTumTrajectory(std::string_view text, std::string_view name) {
  std::vector<StampedPose> poses;
  internal::LineCursor cursor(text, 0, 1);
  internal::TextLine line;
  std::vector<std::string_view> tokens;
  std::vector<double> v;
  std::string why;
  while (cursor.Next(&line)) {
    const std::string_view content = Trimmed(line.text);
    if (content.empty() || content.front() == '#') continue;
    internal::SplitTokens(content, &tokens);
    if (tokens.size() != 8) {
      Fail(name, line.number,
           "a pose line has 8 numbers (timestamp tx ty tz qx qy qz qw), this one has " +
               std::to_string(tokens.size()));
    }
    if (!ParseNumbers(tokens, &v, &why)) Fail(name, line.number, why);
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    const double norm = q.norm();
    if (!(norm >= 0.5 && norm <= 2.0)) {
      Fail(name, line.number,
           "the quaternion's norm is " + internal::ToText(norm) + "; it must be near 1");
    }
    poses.push_back(
        {v[0], Pose::FromRotation(q.normalized().toRotationMatrix(), {v[1], v[2], v[3]})});
  }
  if (poses.empty()) throw ParseError(std::string(name) + ": no pose in the trajectory");
  return poses;
}

std::string TumTrajectoryLine(const StampedPose& pose) {
  Eigen::Quaterniond q(pose.X_WS.R());
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  std::string line;
  for (const double v : {pose.time_s, pose.X_WS.t().x(), pose.X_WS.t().y(), pose.X_WS.t().z(),
                         q.x(), q.y(), q.z(), q.w()}) {
    line += (line.empty() ? "" : " ") + internal::ToText(v);
  }
  return line + "\n";
}

std::vector<StampedPose> ReadTumTrajectory(const std::filesystem::path& path) {
  return ParseTumTrajectory(internal::ReadFileText(path), path.string());
}

Pose ParsePoseMatrix(std::string_view text, std::string_view name) {
  internal::LineCursor cursor(text, 0, 1);
  internal::TextLine line;
  std::vector<std::string_view> tokens;
  std::vector<double> v;
  std::string why;
  Eigen::Matrix4d X = Eigen::Matrix4d::Zero();
  int row = 0;
  while (cursor.Next(&line)) {
    const std::string_view content = Trimmed(line.text);
    if (content.empty()) continue;
    if (row == 4) Fail(name, line.number, "a pose matrix has 4 rows; this is a fifth");
    internal::SplitTokens(content, &tokens);
    if (tokens.size() != 4) {
      Fail(name, line.number,
           "a pose matrix row has 4 numbers, this one has " + std::to_string(tokens.size()));
    }
    if (!ParseNumbers(tokens, &v, &why)) Fail(name, line.number, why);
    for (int col = 0; col < 4; ++col) X(row, col) = v[static_cast<std::size_t>(col)];
    ++row;
  }
  if (row != 4) {
    throw ParseError(std::string(name) + ": a pose matrix has 4 rows, this file has " +
                     std::to_string(row));
  }
  const double last_row_error = (X.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff();
  if (last_row_error > 1e-6) {
    throw ParseError(std::string(name) + ": the last row of a pose matrix must be 0 0 0 1");
  }
  try {
    return Pose::FromRotation(NearestRotation(X.topLeftCorner<3, 3>(), "rotation"),
                              X.topRightCorner<3, 1>());
  } catch (const std::invalid_argument& e) {
    throw ParseError(std::string(name) + ": " + e.what());
  }
}

Pose ReadPoseMatrix(const std::filesystem::path& path) {
  return ParsePoseMatrix(internal::ReadFileText(path), path.string());
}

std::optional<double> TimestampFromFileName(const std::filesystem::path& path) {
  const std::string stem = path.stem().string();
  if (stem.empty() || !std::isdigit(static_cast<unsigned char>(stem.front()))) return std::nullopt;
  double value = 0.0;
  if (internal::ParseFiniteDouble(stem, &value) != internal::NumberStatus::kOk) {
    return std::nullopt;
  }
  return value;
}

std::filesystem::path PoseMatrixPathFor(const std::filesystem::path& frame) {
  const std::string name = frame.filename().string();
  return frame.parent_path() / (name.substr(0, name.find('.')) + ".pose.txt");
}

std::optional<std::size_t> NearestPoseInTime(std::span<const StampedPose> trajectory, double time_s,
                                             double max_gap_s) {
  RequireValue(std::isfinite(time_s), "time_s", time_s, "must be finite");
  RequireValue(std::isfinite(max_gap_s) && max_gap_s >= 0.0, "max_gap_s", max_gap_s,
               "must be finite and >= 0");
  std::optional<std::size_t> best;
  double best_gap = max_gap_s;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const double gap = std::abs(trajectory[i].time_s - time_s);
    if (gap < best_gap || (gap == best_gap && !best.has_value())) {
      best = i;
      best_gap = gap;
    }
  }
  return best;
}

std::string_view ToString(PoseMatch match) {
  switch (match) {
    case PoseMatch::kAuto:
      return "auto";
    case PoseMatch::kOrder:
      return "order";
    case PoseMatch::kTime:
      return "time";
  }
  return "unknown";
}

PoseMatch PoseMatchFromString(std::string_view name, std::string_view field) {
  return internal::EnumFromText<PoseMatch>(name, 3, field);
}

std::vector<Pose> PosesForFrames(std::span<const StampedPose> trajectory,
                                 const std::vector<std::filesystem::path>& frames, PoseMatch match,
                                 double max_gap_s, std::string_view trajectory_name) {
  RequireValue(std::isfinite(max_gap_s) && max_gap_s >= 0.0, "max_gap_s", max_gap_s,
               "must be finite and >= 0 (s)");
  std::vector<std::optional<double>> times;
  for (const std::filesystem::path& frame : frames) times.push_back(TimestampFromFileName(frame));
  if (match == PoseMatch::kAuto) {
    const bool all_timed =
        !frames.empty() &&
        std::all_of(times.begin(), times.end(), [](const auto& t) { return t.has_value(); });
    match = all_timed ? PoseMatch::kTime : PoseMatch::kOrder;
  }
  std::vector<Pose> poses;
  poses.reserve(frames.size());
  if (match == PoseMatch::kOrder) {
    if (trajectory.size() != frames.size()) {
      throw ParseError(std::string(trajectory_name) + ": " + std::to_string(trajectory.size()) +
                       " poses for " + std::to_string(frames.size()) +
                       " frames; matched by order, the counts must be equal (or name the frames "
                       "by their timestamps to match by time)");
    }
    for (const StampedPose& pose : trajectory) poses.push_back(pose.X_WS);
    return poses;
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!times[i].has_value()) {
      throw ParseError(frames[i].string() + ": no timestamp in the file name to match a pose of " +
                       std::string(trajectory_name) + " by time");
    }
    const std::optional<std::size_t> nearest = NearestPoseInTime(trajectory, *times[i], max_gap_s);
    if (!nearest.has_value()) {
      throw ParseError(frames[i].string() + ": no pose of " + std::string(trajectory_name) +
                       " within " + internal::ToText(max_gap_s) + " s of its time " +
                       internal::ToText(*times[i]));
    }
    poses.push_back(trajectory[*nearest].X_WS);
  }
  return poses;
}

}  // namespace foothold
