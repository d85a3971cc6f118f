// libFuzzer target: the pose file readers (io/pose_file.h) on arbitrary text, read both as a TUM
// trajectory and as a 4x4 pose matrix. Each must read it or throw foothold::ParseError whose
// message starts with the source name. What it reads must be a rigid pose (R orthonormal to
// 1e-12 with det +1, finite t), and a trajectory written back with round-trip digits must read
// back (TumTrajectoryLine) to the same times and translations and to rotations within 1e-12.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "foothold/common/error.h"
#include "foothold/io/pose_file.h"
#include "fuzz_input.h"

namespace {

using foothold::fuzz::Check;

void CheckRigid(const foothold::Pose& X) {
  const Eigen::Matrix3d& R = X.R();
  Check((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-12);
  Check(std::abs(R.determinant() - 1.0) <= 1e-12);
  Check(X.t().allFinite());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<foothold::StampedPose> poses = foothold::ParseTumTrajectory(text, "fuzz.txt");
    Check(!poses.empty());
    std::string written;
    for (const foothold::StampedPose& p : poses) {
      Check(std::isfinite(p.time_s));
      CheckRigid(p.X_WS);
      written += foothold::TumTrajectoryLine(p);
    }
    const std::vector<foothold::StampedPose> back =
        foothold::ParseTumTrajectory(written, "fuzz-round-trip.txt");
    Check(back.size() == poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      Check(back[i].time_s == poses[i].time_s);
      Check(back[i].X_WS.t() == poses[i].X_WS.t());
      Check((back[i].X_WS.R() - poses[i].X_WS.R()).cwiseAbs().maxCoeff() <= 1e-12);
    }
  } catch (const foothold::ParseError& e) {
    Check(std::string_view(e.what()).starts_with("fuzz.txt"));
  }
  try {
    CheckRigid(foothold::ParsePoseMatrix(text, "fuzz.pose.txt"));
  } catch (const foothold::ParseError& e) {
    Check(std::string_view(e.what()).starts_with("fuzz.pose.txt"));
  }
  return 0;
}
