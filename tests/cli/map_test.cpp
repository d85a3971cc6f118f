// End-to-end: `foothold scene --walk` writes a walk (frames in the sensor frame, the trajectory,
// the truth), `foothold map` fuses it into one map that `foothold evaluate` judges and
// `foothold plan` plans over; poses from matrix files and viewpoints; the errors it reports.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "foothold/io/cloud_io.h"
#include "support/run_command.h"
#include "support/test_data.h"

namespace foothold {
namespace {

namespace fs = std::filesystem;

class MapCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::MakeTempDir("map_cli"));
    const test::CommandResult r =
        Cli("scene --walk 4 --width 320 --height 240 --out " + Path("walk"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static test::CommandResult Cli(const std::string& args) {
    return test::RunCommand(std::string("'") + FOOTHOLD_CLI_PATH + "' " + args);
  }
  static std::string Path(const std::string& name) { return "'" + (*dir_ / name).string() + "'"; }
  static std::string Frames() {
    std::string frames;
    for (int i = 0; i < 4; ++i)
      frames += Path("walk/frame-00000" + std::to_string(i) + ".pcd") + " ";
    return frames;
  }
  static nlohmann::json Json(const std::string& name) {
    std::ifstream in(*dir_ / name);
    return nlohmann::json::parse(in);
  }
  static fs::path* dir_;
};
fs::path* MapCli::dir_ = nullptr;

TEST_F(MapCli, MapsAWalkThatEvaluateJudgesAndPlanUses) {
  ASSERT_TRUE(fs::exists(*dir_ / "walk/trajectory.txt"));
  ASSERT_TRUE(fs::exists(*dir_ / "walk/truth.json"));
  // The frames are in the sensor frame: z forward, no viewpoint.
  const PointCloud frame = ReadCloud(*dir_ / "walk/frame-000000.pcd");
  EXPECT_GT(ValidBounds(frame).min().z(), 0.3f);
  const test::CommandResult r = Cli("map " + Frames() + "--foot rect:0.2x0.1 --poses " +
                                    Path("walk/trajectory.txt") + " --out " + Path("map.json") +
                                    " --png " + Path("map.png") + " --view " + Path("map.html"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("map: 4/4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("world up"), std::string::npos) << r.err;
  const nlohmann::json map = Json("map.json");
  EXPECT_EQ(map["frames"], 4);
  EXPECT_EQ(map["foot"], "rect:0.2x0.1");
  EXPECT_EQ(map["updates"].size(), 4u);
  EXPECT_GT(map["updates"][3]["merged"].get<int>(), 0);
  EXPECT_GT(map["patches"].size(), map["updates"][0]["footholds"].get<std::size_t>());
  EXPECT_GT(fs::file_size(*dir_ / "map.png"), 1000u);
  EXPECT_GT(fs::file_size(*dir_ / "map.html"), 100000u);

  const test::CommandResult e = Cli("evaluate " + Path("map.json") + " --truth " +
                                    Path("walk/truth.json") + " --json " + Path("eval.json"));
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.out.find("a walk: the ground any of its 4 frames saw"), std::string::npos) << e.out;
  const nlohmann::json eval = Json("eval.json");
  EXPECT_GE(eval["precision"].get<double>(), 0.99);
  EXPECT_GE(eval["coverage"].get<double>(), 0.6);
  EXPECT_EQ(eval["frame_coverage"].size(), 4u);

  const test::CommandResult p =
      Cli("plan " + Path("map.json") + " --start 0.3,0,0 --start-z 0 --goal 1.2,0.3 --quiet");
  EXPECT_EQ(p.exit_code, 0) << p.err;
}

// Poses from matrix files beside the frames (the 7-Scenes layout), and from viewpoints of clouds
// registered in the world: the same map as from the trajectory.
TEST_F(MapCli, PosesFromMatrixFilesAndViewpointsGiveTheSameMap) {
  // One given up for all three: a registered cloud's up is +z by rule (gravity.h), a sensor
  // frame's is found on its floor.
  const test::CommandResult traj =
      Cli("map " + Frames() + "--foot rect:0.2x0.1 --up 0,0,1 --poses " +
          Path("walk/trajectory.txt") + " --quiet --out " + Path("traj.json"));
  ASSERT_EQ(traj.exit_code, 0) << traj.err;
  fs::create_directories(*dir_ / "matrices");
  fs::create_directories(*dir_ / "registered");
  std::ifstream trajectory(*dir_ / "walk/trajectory.txt");
  std::string line;
  std::string frames_m, frames_r;
  int i = 0;
  while (std::getline(trajectory, line)) {
    if (line.empty() || line[0] == '#') continue;
    double t, x, y, z, qx, qy, qz, qw;
    std::istringstream(line) >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
    const Eigen::Matrix3d R = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    const std::string stem = "frame-00000" + std::to_string(i);
    fs::copy_file(*dir_ / ("walk/" + stem + ".pcd"), *dir_ / ("matrices/" + stem + ".pcd"));
    std::ofstream pose(*dir_ / ("matrices/" + stem + ".pose.txt"));
    pose.precision(17);
    for (int r = 0; r < 3; ++r) {
      pose << R(r, 0) << "\t" << R(r, 1) << "\t" << R(r, 2) << "\t" << Eigen::Vector3d(x, y, z)(r)
           << "\r\n";
    }
    pose << "0 0 0 1\r\n";
    PointCloud cloud = ReadCloud(*dir_ / ("walk/" + stem + ".pcd"));
    for (Eigen::Vector3f& q : cloud.points) {
      if (IsValidPoint(q)) q = (R * q.cast<double>() + Eigen::Vector3d(x, y, z)).cast<float>();
    }
    cloud.sensor_origin = Eigen::Vector3d(x, y, z);
    cloud.sensor_orientation = Eigen::Quaterniond(R);
    cloud.has_viewpoint = true;
    WriteCloud(cloud, *dir_ / ("registered/" + stem + ".pcd"));
    frames_m += Path("matrices/" + stem + ".pcd") + " ";
    frames_r += Path("registered/" + stem + ".pcd") + " ";
    ++i;
  }
  ASSERT_EQ(i, 4);
  const test::CommandResult m = Cli(
      "map " + frames_m + "--foot rect:0.2x0.1 --up 0,0,1 --quiet --out " + Path("matrices.json"));
  ASSERT_EQ(m.exit_code, 0) << m.err;
  const test::CommandResult v =
      Cli("map " + frames_r + "--foot rect:0.2x0.1 --up 0,0,1 --quiet --out " +
          Path("registered.json"));
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const nlohmann::json a = Json("traj.json"), b = Json("matrices.json"),
                       c = Json("registered.json");
  EXPECT_EQ(a["patches"].size(), b["patches"].size());
  // The registered clouds were rounded to float in W, so their map is close, not identical.
  const double n = static_cast<double>(a["patches"].size());
  EXPECT_NEAR(static_cast<double>(c["patches"].size()), n, 0.05 * n);
  for (std::size_t k = 0; k < a["patches"].size(); ++k) {
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(a["patches"][k]["foothold"]["p"][d].get<double>(),
                  b["patches"][k]["foothold"]["p"][d].get<double>(), 1e-6);
    }
  }
}

TEST_F(MapCli, MissingPosesAndBadFilesAreReported) {
  const test::CommandResult none =
      Cli("map " + Path("walk/frame-000000.pcd") + " --foot rect:0.2x0.1 --quiet");
  EXPECT_EQ(none.exit_code, 3);
  EXPECT_NE(none.err.find("no pose for this frame: give --poses TRAJ.txt, put a 4x4 pose matrix "
                          "file"),
            std::string::npos)
      << none.err;
  const test::CommandResult count =
      Cli("map " + Path("walk/frame-000000.pcd") + " --foot rect:0.2x0.1 --quiet --poses " +
          Path("walk/trajectory.txt"));
  EXPECT_EQ(count.exit_code, 3);
  EXPECT_NE(count.err.find("4 poses for 1 frames; matched by order"), std::string::npos)
      << count.err;
  {
    std::ofstream bad(*dir_ / "bad.txt");
    bad << "0 1 2 3\n";
  }
  const test::CommandResult bad = Cli("map " + Path("walk/frame-000000.pcd") +
                                      " --foot rect:0.2x0.1 --quiet --poses " + Path("bad.txt"));
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_NE(bad.err.find("bad.txt:1: a pose line has 8 numbers"), std::string::npos) << bad.err;
  EXPECT_EQ(Cli("map " + Path("walk/frame-000000.pcd") + " --poses " + Path("bad.txt")).exit_code,
            2);  // no --foot
  EXPECT_EQ(Cli("map " + Frames() + "--foot rect:0.2x0.1 --match nearest --poses " +
                Path("walk/trajectory.txt"))
                .exit_code,
            2);
  const test::CommandResult region = Cli("map " + Frames() + "--foot rect:0.2x0.1 --region 0");
  EXPECT_EQ(region.exit_code, 2);
  EXPECT_NE(region.err.find("--region: must be a length > 0 (m) or inf, not 0"), std::string::npos)
      << region.err;
  // inf keeps every foothold: the map file says the region is unbounded.
  const test::CommandResult unbounded =
      Cli("map " + Frames() + "--foot rect:0.2x0.1 --region inf --quiet --poses " +
          Path("walk/trajectory.txt") + " --out " + Path("unbounded.json"));
  ASSERT_EQ(unbounded.exit_code, 0) << unbounded.err;
  EXPECT_TRUE(Json("unbounded.json")["region_radius"].is_null());
}

}  // namespace
}  // namespace foothold
