// Pose files: TUM trajectories and 4x4 matrix files parsed exactly, their errors named by file
// and line, the nearest rotation proven against brute force, time matching against a linear
// scan, and the real 7-Scenes pose files.
#include "foothold/io/pose_file.h"

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "foothold/common/error.h"
#include "foothold/geometry/so3.h"
#include "support/test_data.h"
#include "support/thrown_message.h"

namespace foothold {
namespace {

using test::ThrownMessage;

TEST(ParseTumTrajectory, ReadsPosesSkippingCommentsAndBlankLines) {
  const std::string text =
      "# timestamp tx ty tz qx qy qz qw\n"
      "\n"
      "1305031102.175304 1.3405 0.6266 1.6575 0.6574 0.6126 -0.2949 -0.3248\r\n"
      "  1305031102.211214\t1.3303 0.6256 1.6464 0.6579 0.6161 -0.2932 -0.3189  \n"
      "1305031103 0 0 0 0 0 0 2\n";
  const std::vector<StampedPose> poses = ParseTumTrajectory(text, "traj.txt");
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_DOUBLE_EQ(poses[0].time_s, 1305031102.175304);
  EXPECT_DOUBLE_EQ(poses[1].time_s, 1305031102.211214);
  EXPECT_EQ(poses[0].X_WS.t(), Eigen::Vector3d(1.3405, 0.6266, 1.6575));
  const Eigen::Quaterniond q = Eigen::Quaterniond(-0.3248, 0.6574, 0.6126, -0.2949).normalized();
  EXPECT_TRUE(poses[0].X_WS.R().isApprox(q.toRotationMatrix(), 1e-12));
  // A quaternion of norm 2 is normalized: (0 0 0 2) is the identity.
  EXPECT_TRUE(poses[2].X_WS.R().isApprox(Eigen::Matrix3d::Identity(), 1e-15));
}

TEST(ParseTumTrajectory, RejectsBadLinesNamingFileAndLine) {
  EXPECT_EQ(ThrownMessage([] { ParseTumTrajectory("# only\n1 2 3 4 5 6 7\n", "t.txt"); }),
            "t.txt:2: a pose line has 8 numbers (timestamp tx ty tz qx qy qz qw), this one has 7");
  EXPECT_EQ(ThrownMessage([] { ParseTumTrajectory("1 2 3 4 0 0 0 x\n", "t.txt"); }),
            "t.txt:1: \"x\" is not a finite number");
  EXPECT_EQ(ThrownMessage([] { ParseTumTrajectory("1 2 3 4 0 0 0 nan\n", "t.txt"); }),
            "t.txt:1: \"nan\" is not a finite number");
  EXPECT_EQ(ThrownMessage([] { ParseTumTrajectory("1 2 3 4 0 0 0 0.1\n", "t.txt"); }),
            "t.txt:1: the quaternion's norm is 0.1; it must be near 1");
  EXPECT_EQ(ThrownMessage([] { ParseTumTrajectory("# nothing\n\n", "t.txt"); }),
            "t.txt: no pose in the trajectory");
  EXPECT_THROW(ReadTumTrajectory("/nonexistent/traj.txt"), ParseError);
}

TEST(TumTrajectoryLine, ReadsBackExactlyButForTheRotationsRounding) {
  std::mt19937 rng(21);
  std::normal_distribution<double> n(0.0, 1.0);
  std::string text;
  std::vector<StampedPose> poses;
  for (int i = 0; i < 100; ++i) {
    poses.push_back({1e9 + n(rng), Pose(Eigen::Vector3d(n(rng), n(rng), n(rng)),
                                        Eigen::Vector3d(n(rng), n(rng), 10.0 * n(rng)))});
    text += TumTrajectoryLine(poses.back());
  }
  const std::vector<StampedPose> back = ParseTumTrajectory(text, "written.txt");
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(back[i].time_s, poses[i].time_s);
    EXPECT_EQ(back[i].X_WS.t(), poses[i].X_WS.t());
    EXPECT_LT((back[i].X_WS.R() - poses[i].X_WS.R()).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(ParsePoseMatrix, ReadsTheSevenScenesLayout) {
  // Tabs, CRLF, three-digit exponents and float-rounded rotations, as 7-Scenes writes them.
  // A turn of 30 degrees about z, to 8 digits.
  const std::string text =
      "  8.6602540e-001\t -5.0000000e-001\t  0.0000000e+000\t  1.2500000e-001\t\r\n"
      "  5.0000000e-001\t  8.6602540e-001\t  0.0000000e+000\t -2.5000000e-001\t\r\n"
      "  0.0000000e+000\t  0.0000000e+000\t  1.0000000e+000\t  7.5000000e-001\t\r\n"
      "  0.0000000e+000\t  0.0000000e+000\t  0.0000000e+000\t  1.0000000e+000\t\r\n";
  const Pose X = ParsePoseMatrix(text, "frame.pose.txt");
  EXPECT_EQ(X.t(), Eigen::Vector3d(0.125, -0.25, 0.75));
  EXPECT_LT((X.R().transpose() * X.R() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(X.R().determinant(), 1.0, 1e-14);
  EXPECT_TRUE(X.R().isApprox(Exp(Eigen::Vector3d(0, 0, M_PI / 6)), 1e-7));
}

TEST(ParsePoseMatrix, RejectsWhatIsNotARigidPose) {
  const std::string identity = "1 0 0 0\n0 1 0 0\n0 0 1 0\n";
  EXPECT_EQ(ThrownMessage([&] { ParsePoseMatrix(identity, "p.txt"); }),
            "p.txt: a pose matrix has 4 rows, this file has 3");
  EXPECT_EQ(ThrownMessage([&] { ParsePoseMatrix(identity + "0 0 0 1\n0 0 0 1\n", "p.txt"); }),
            "p.txt:5: a pose matrix has 4 rows; this is a fifth");
  EXPECT_EQ(ThrownMessage([&] { ParsePoseMatrix("1 0 0\n", "p.txt"); }),
            "p.txt:1: a pose matrix row has 4 numbers, this one has 3");
  EXPECT_EQ(ThrownMessage([&] { ParsePoseMatrix(identity + "0 0 1 1\n", "p.txt"); }),
            "p.txt: the last row of a pose matrix must be 0 0 0 1");
  EXPECT_EQ(
      ThrownMessage([&] { ParsePoseMatrix("-1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n", "p.txt"); }),
      "p.txt: rotation det = -1: must be > 0 (a rotation, not a reflection)");
  EXPECT_EQ(
      ThrownMessage([&] { ParsePoseMatrix("1.1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n", "p.txt"); }),
      "p.txt: rotation |R^T R - I| = 0.2100000000000002: must be <= 0.01 (a rotation, "
      "rounded)");
  EXPECT_THROW(ReadPoseMatrix("/nonexistent/frame.pose.txt"), ParseError);
}

// The polar factor is the nearest rotation: no rotation near it is closer (Frobenius) to R.
TEST(NearestRotation, NoNearbyRotationIsCloserBruteForce) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d Q = Exp(Eigen::Vector3d(n(rng), n(rng), n(rng)));
    Eigen::Matrix3d R = Q;
    for (int i = 0; i < 9; ++i) R(i / 3, i % 3) += 1e-3 * n(rng);
    const Eigen::Matrix3d N = NearestRotation(R, "R");
    ASSERT_LT((N.transpose() * N - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    ASSERT_NEAR(N.determinant(), 1.0, 1e-14);
    const double best = (N - R).norm();
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector3d d(n(rng), n(rng), n(rng));
      const Eigen::Matrix3d other = N * Exp(1e-3 * d);
      ASSERT_GE((other - R).norm(), best - 1e-15) << "trial " << trial;
    }
  }
  EXPECT_THROW(NearestRotation(Eigen::Matrix3d::Constant(std::nan("")), "R"),
               std::invalid_argument);
}

TEST(TimestampFromFileName, ReadsTumStyleNamesOnly) {
  EXPECT_DOUBLE_EQ(*TimestampFromFileName("rgbd/depth/1305031102.160407.png"), 1305031102.160407);
  EXPECT_DOUBLE_EQ(*TimestampFromFileName("12.pcd"), 12.0);
  EXPECT_FALSE(TimestampFromFileName("frame-000150.depth.png").has_value());
  EXPECT_FALSE(TimestampFromFileName("scan_12.pcd").has_value());
  EXPECT_FALSE(TimestampFromFileName(".pcd").has_value());
  EXPECT_FALSE(TimestampFromFileName("-1.pcd").has_value());
}

TEST(PoseMatrixPathFor, ReplacesEverythingAfterTheFirstDot) {
  EXPECT_EQ(PoseMatrixPathFor("seq/frame-000150.depth.png"), "seq/frame-000150.pose.txt");
  EXPECT_EQ(PoseMatrixPathFor("frame-7.pcd"), "frame-7.pose.txt");
}

TEST(NearestPoseInTime, MatchesALinearScanAndHonoursTheGap) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::vector<StampedPose> trajectory(40);
  for (StampedPose& p : trajectory) p.time_s = std::round(u(rng) * 100.0) / 100.0;
  for (int trial = 0; trial < 500; ++trial) {
    const double t = u(rng);
    const double gap = 0.05;
    std::optional<std::size_t> expected;
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
      const double d = std::abs(trajectory[i].time_s - t);
      if (d > gap) continue;
      if (!expected || d < std::abs(trajectory[*expected].time_s - t)) expected = i;
    }
    ASSERT_EQ(NearestPoseInTime(trajectory, t, gap), expected) << "t = " << t;
  }
  EXPECT_THROW(NearestPoseInTime(trajectory, std::nan(""), 0.1), std::invalid_argument);
  EXPECT_THROW(NearestPoseInTime(trajectory, 1.0, -0.1), std::invalid_argument);
}

TEST(PosesForFrames, MatchesByOrderOrByTime) {
  std::vector<StampedPose> trajectory(3);
  for (int i = 0; i < 3; ++i) {
    trajectory[static_cast<std::size_t>(i)].time_s = 100.0 + i;
    trajectory[static_cast<std::size_t>(i)].X_WS =
        Pose(Eigen::Vector3d::Zero(), Eigen::Vector3d(i, 0, 0));
  }
  const std::vector<std::filesystem::path> named = {"a.pcd", "b.pcd", "c.pcd"};
  const std::vector<Pose> by_order = PosesForFrames(trajectory, named, PoseMatch::kAuto, 0.02, "t");
  ASSERT_EQ(by_order.size(), 3u);
  EXPECT_EQ(by_order[2].t().x(), 2.0);
  const std::vector<std::filesystem::path> timed = {"101.005.png", "100.png"};
  const std::vector<Pose> by_time = PosesForFrames(trajectory, timed, PoseMatch::kAuto, 0.02, "t");
  ASSERT_EQ(by_time.size(), 2u);
  EXPECT_EQ(by_time[0].t().x(), 1.0);
  EXPECT_EQ(by_time[1].t().x(), 0.0);
  EXPECT_EQ(ThrownMessage([&] { PosesForFrames(trajectory, timed, PoseMatch::kOrder, 0.02, "t"); }),
            "t: 3 poses for 2 frames; matched by order, the counts must be equal (or name the "
            "frames by their timestamps to match by time)");
  EXPECT_EQ(ThrownMessage([&] { PosesForFrames(trajectory, named, PoseMatch::kTime, 0.02, "t"); }),
            "a.pcd: no timestamp in the file name to match a pose of t by time");
  EXPECT_EQ(ThrownMessage([&] {
              PosesForFrames(trajectory, {std::filesystem::path("105.png")}, PoseMatch::kTime, 0.02,
                             "t");
            }),
            "105.png: no pose of t within 0.02 s of its time 105");
  EXPECT_EQ(PoseMatchFromString("time"), PoseMatch::kTime);
  EXPECT_EQ(ThrownMessage([] { PoseMatchFromString("nearest", "--match"); }),
            "--match = \"nearest\": must be one of auto, order, time");
}

// The 20 pose files of the real 7-Scenes sequence (../shared/data/real/SOURCES.md): each a
// rounded rotation (det 0.9998) made exact, the camera moving 8.4 cm and panning about 11.7
// degrees over the sequence.
TEST(ReadPoseMatrixReal, SevenScenesRedKitchen) {
  FOOTHOLD_REAL_DATA_FILE(first, "sequences/7scenes_redkitchen/frame-000150.pose.txt");
  std::vector<Pose> poses;
  for (int i = 150; i < 170; ++i) {
    const std::filesystem::path path =
        first.parent_path() / ("frame-000" + std::to_string(i) + ".pose.txt");
    poses.push_back(ReadPoseMatrix(path));
    const Eigen::Matrix3d& R = poses.back().R();
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  }
  const double moved = (poses.back().t() - poses.front().t()).norm();
  EXPECT_NEAR(moved, 0.084, 0.01);
  const double turned = Log(poses.front().R().transpose() * poses.back().R()).norm();
  EXPECT_NEAR(turned * 180.0 / M_PI, 11.7, 1.5);
}

}  // namespace
}  // namespace foothold
