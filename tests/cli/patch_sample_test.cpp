// End-to-end tests of `foothold patch sample`: the built CLI is run on patch files and the clouds
// it writes are read back and checked against the patches.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/io/cloud_io.h"
#include "foothold/io/patch_json.h"
#include "support/run_command.h"
#include "support/test_data.h"

namespace foothold {
namespace {

namespace fs = std::filesystem;

const char* const kTwoPatches = R"({"patches": [
  {"surface": "sphere", "boundary": "circle", "k": [-4.0], "d": [0.2],
   "r": [0.3, -0.2, 0.1], "t": [0.5, 1.0, 0.4], "id": 0},
  {"surface": "hyperbolic_paraboloid", "boundary": "ellipse", "k": [2.5, -6.0], "d": [0.15, 0.1],
   "r": [0, 1.2, 0], "t": [-0.7, 0.7, 0.1], "id": 1}]})";

class PatchSampleCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::MakeTempDir("patch_sample_cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }

  static test::CommandResult Run(const std::string& args) {
    return test::RunCommand(std::string("'") + FOOTHOLD_CLI_PATH + "' " + args);
  }

  static std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

  fs::path dir_;
};

// The points of a cloud file written by the command, read with the library's reader.
std::vector<Eigen::Vector3d> ReadCloudPoints(const fs::path& path) {
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3f& p : ReadCloud(path).points) points.push_back(p.cast<double>());
  return points;
}

// Distance along the normal from a world point to the patch, and whether it is inside the boundary.
double NormalOffset(const Patch& p, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d q = p.pose().ToLocal(p_W);
  return p.NormalLocal(q.head<2>()).z() * (q.z() - p.Height(q.head<2>()));
}

TEST_F(PatchSampleCli, PointsLieOnThePatchesInEveryFormat) {
  const fs::path patches = Write("two.json", kTwoPatches);
  const PatchFile file = ReadPatches(patches);
  for (const char* ext : {".pcd", ".ply"}) {
    const fs::path out = dir_ / (std::string("cloud") + ext);
    const test::CommandResult r =
        Run("patch sample " + Quote(patches) + " --out " + Quote(out) + " --points 400 --seed 5");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("wrote 800 points from 2 patches"), std::string::npos) << r.out;
    const std::vector<Eigen::Vector3d> points = ReadCloudPoints(out);
    ASSERT_EQ(points.size(), 800u) << ext;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Patch& p = file.patches[i / 400].patch;  // patch by patch, in file order
      const Eigen::Vector3d q = p.pose().ToLocal(points[i]);
      EXPECT_TRUE(p.boundary().Contains(q.head<2>(), 1e-5)) << ext << " point " << i;
      EXPECT_LT(std::abs(NormalOffset(p, points[i])), 1e-6) << ext << " point " << i;
    }
  }
}

TEST_F(PatchSampleCli, DefaultsToAThousandPointsPerPatch) {
  const fs::path patches = Write("two.json", kTwoPatches);
  const fs::path out = dir_ / "cloud.pcd";
  const test::CommandResult r = Run("patch sample " + Quote(patches) + " --out " + Quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadCloudPoints(out).size(), 2000u);
}

TEST_F(PatchSampleCli, NoiseIsAlongTheNormalWithTheGivenSigma) {
  const fs::path patches = Write("plane.json", R"({"surface": "plane", "boundary": "rectangle",
      "k": [0, 0], "d": [0.4, 0.3], "r": [0.2, 0.1, -0.4], "t": [1, 2, 0.5]})");
  const fs::path out = dir_ / "noisy.ply";
  const test::CommandResult r = Run("patch sample " + Quote(patches) + " --out " + Quote(out) +
                                    " --points 10000 --noise 0.02 --seed 9");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Patch plane = ReadPatches(patches).patches[0].patch;
  const std::vector<Eigen::Vector3d> points = ReadCloudPoints(out);
  ASSERT_EQ(points.size(), 10000u);
  double sum2 = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = plane.pose().ToLocal(p);
    EXPECT_TRUE(plane.boundary().Contains(q.head<2>(), 1e-5));  // no tangential noise
    sum2 += q.z() * q.z();
  }
  EXPECT_NEAR(std::sqrt(sum2 / points.size()), 0.02, 0.02 * 5 / std::sqrt(2.0 * 10000));
}

TEST_F(PatchSampleCli, TheSeedMakesTheCloud) {
  const fs::path patches = Write("two.json", kTwoPatches);
  auto cloud = [&](int seed, const std::string& name) {
    const fs::path out = dir_ / name;
    const test::CommandResult r = Run("patch sample " + Quote(patches) + " --out " + Quote(out) +
                                      " --points 50 --seed " + std::to_string(seed));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return ReadCloudPoints(out);
  };
  EXPECT_EQ(cloud(3, "a.pcd"), cloud(3, "b.pcd"));
  EXPECT_NE(cloud(3, "a.pcd"), cloud(4, "c.pcd"));
}

TEST_F(PatchSampleCli, MalformedJsonExitsWithInputErrorNamingTheFile) {
  const fs::path patches = Write("broken.json", R"({"surface": "plane", "k": [0, 0,]})");
  const test::CommandResult r =
      Run("patch sample " + Quote(patches) + " --out " + Quote(dir_ / "x.pcd"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(patches.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("malformed JSON at byte"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.pcd"));
}

TEST_F(PatchSampleCli, InvalidPatchExitsWithInputErrorNamingTheField) {
  const fs::path patches = Write("bad.json", R"({"patches": [
      {"surface": "plane", "boundary": "circle", "k": [0, "abc"], "d": [0.1], "r": [0, 0, 0],
       "t": [0, 0, 0]}]})");
  const test::CommandResult r =
      Run("patch sample " + Quote(patches) + " --out " + Quote(dir_ / "x.pcd"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(patches.string() + ": patches[0].k[1] = \"abc\": must be a number"),
            std::string::npos)
      << r.err;
}

TEST_F(PatchSampleCli, MissingPatchFileExitsWithInputError) {
  const test::CommandResult r =
      Run("patch sample " + Quote(dir_ / "none.json") + " --out " + Quote(dir_ / "x.pcd"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("none.json"), std::string::npos) << r.err;
}

TEST_F(PatchSampleCli, BadArgumentsAreUsageErrors) {
  const fs::path patches = Write("two.json", kTwoPatches);
  const std::string out = " --out " + Quote(dir_ / "x.pcd");
  EXPECT_EQ(Run("patch sample " + Quote(patches)).exit_code, 2);  // no --out
  EXPECT_EQ(Run("patch sample " + Quote(patches) + " --out " + Quote(dir_ / "x.txt")).exit_code, 2);
  EXPECT_EQ(Run("patch sample " + Quote(patches) + out + " --points -1").exit_code, 2);
  EXPECT_EQ(Run("patch sample " + Quote(patches) + out + " --points many").exit_code, 2);
  EXPECT_EQ(Run("patch sample " + Quote(patches) + out + " --noise -0.1").exit_code, 2);
  EXPECT_EQ(Run("patch sample" + out).exit_code, 2);  // no PATCH
  EXPECT_EQ(Run("patch").exit_code, 2);               // no subcommand
}

}  // namespace
}  // namespace foothold
