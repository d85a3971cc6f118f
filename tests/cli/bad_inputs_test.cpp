// End-to-end: the CLI's exit codes (docs/conventions.md) and its answers to the bad inputs of
// docs/bad-inputs.md. Every error goes to stderr, names the file and where in it, and nothing
// is printed on stdout.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_command.h"
#include "support/test_data.h"

namespace foothold {
namespace {

namespace fs = std::filesystem;

class BadInputsCli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::MakeTempDir("bad_inputs_cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes `text` to a file in the test folder; returns its quoted path.
  std::string File(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return "'" + (dir_ / name).string() + "'";
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  static test::CommandResult Run(const std::string& args) {
    return test::RunCommand(std::string("'") + FOOTHOLD_CLI_PATH + "' " + args);
  }
  // An input error: exit 3, stderr holding every piece, nothing on stdout.
  static void ExpectInputError(const test::CommandResult& r,
                               std::initializer_list<std::string> pieces) {
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    for (const std::string& p : pieces) EXPECT_NE(r.err.find(p), std::string::npos) << r.err;
  }

  fs::path dir_;
};

const char* const kPlane =
    R"({"surface": "plane", "boundary": "rectangle", "k": [0, 0], "d": [0.15, 0.08],
        "r": [0, 0, 0], "t": [0, 0, 0]})";

std::string Pcd(const std::string& fields, const std::string& sizes, const std::string& types,
                int points, const std::string& data) {
  const std::string n = std::to_string(points);
  return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + sizes + "\nTYPE " + types + "\nWIDTH " + n +
         "\nHEIGHT 1\nPOINTS " + n + "\nDATA " + data + "\n";
}

TEST_F(BadInputsCli, ExitCodeSuccessWhenAFootFits) {
  const test::CommandResult r =
      Run("contact --patch " + File("p.json", kPlane) + " --foot rect:0.2x0.1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(BadInputsCli, ExitCodeNoFootholdWhenAFootIsBiggerThanEveryPatch) {
  const test::CommandResult r =
      Run("contact --patch " + File("p.json", kPlane) + " --foot rect:0.5x0.3");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out);  // the JSON is printed all the same
  ASSERT_EQ(out["contacts"].size(), 1u);
  EXPECT_TRUE(out["contacts"][0]["contact"].is_null());
  EXPECT_NE(out["contacts"][0]["reason"].get<std::string>().find("does not fit"),
            std::string::npos);
  // An empty patch file has no foothold either.
  EXPECT_EQ(Run("contact --patch " + File("none.json", "[]") + " --foot sphere:0.05").exit_code, 1);
}

TEST_F(BadInputsCli, ExitCodeUsageError) {
  EXPECT_EQ(Run("contact --foot rect:0.2x0.1").exit_code, 2);  // --patch missing
  EXPECT_EQ(Run("contact --patch x.json --foot rect:0.2x0.1 --bogus").exit_code, 2);
  EXPECT_EQ(Run("contact --patch x.json --foot rect:0.2x0.1 --yaw abc").exit_code, 2);
  EXPECT_EQ(Run("frobnicate").exit_code, 2);
}

TEST_F(BadInputsCli, ExitCodeInputErrorNamesTheFile) {
  ExpectInputError(Run("info " + Path("missing.pcd")), {Path("missing.pcd"), "no such file"});
  ExpectInputError(Run("contact --patch " + Path("missing.json") + " --foot sphere:0.05"),
                   {Path("missing.json")});
}

TEST_F(BadInputsCli, EmptyAndAllNanClouds) {
  test::CommandResult r =
      Run("info --json " + File("empty.pcd", Pcd("x y z", "4 4 4", "F F F", 0, "ascii")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points"], 0);
  EXPECT_EQ(j["valid_points"], 0);
  r = Run("info --json " +
          File("nan.pcd", Pcd("x y z", "4 4 4", "F F F", 2, "ascii") + "nan nan nan\nnan 1 2\n"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points"], 2);
  EXPECT_EQ(j["valid_points"], 0);
}

TEST_F(BadInputsCli, TruncatedAndOversizedClouds) {
  std::string binary = Pcd("x y z", "4 4 4", "F F F", 2, "binary") + std::string(20, '\1');
  ExpectInputError(Run("info " + File("cut.pcd", binary)),
                   {Path("cut.pcd") + ": byte", "binary data ends after 20 bytes"});
  ExpectInputError(Run("info " + File("cut.ply",
                                      "ply\nformat binary_little_endian 1.0\n"
                                      "element vertex 2\nproperty float x\n"
                                      "property float y\nproperty float z\n"
                                      "end_header\n" +
                                          std::string(12, '\1'))),
                   {Path("cut.ply")});
  ExpectInputError(
      Run("info " + File("big.pcd", Pcd("x y z", "4 4 4", "F F F", 134217729, "binary"))),
      {Path("big.pcd"), "POINTS 134217729 exceeds the limit"});
}

TEST_F(BadInputsCli, PcdWithoutXyzWithWrongTypesOrALyingHeader) {
  ExpectInputError(Run("info " + File("noz.pcd", Pcd("x y", "4 4", "F F", 1, "ascii") + "1 2\n")),
                   {Path("noz.pcd") + ":2: no field z"});
  ExpectInputError(
      Run("info " + File("type.pcd", Pcd("x y z", "4 4 4", "F F X", 1, "ascii") + "1 2 3\n")),
      {Path("type.pcd") + ":4:", "TYPE 'X' of field 'z' is not F, I or U"});
  ExpectInputError(
      Run("info " + File("size.pcd", Pcd("x y z", "4 4 3", "F F F", 1, "ascii") + "1 2 3\n")),
      {Path("size.pcd") + ":3:", "TYPE F with SIZE 3"});
  std::string lying = Pcd("x y z", "4 4 4", "F F F", 3, "ascii") + "1 2 3\n4 5 6\n";
  ExpectInputError(Run("info " + File("lying.pcd", lying)),
                   {Path("lying.pcd"), "ascii data ends after 2 points", "declares 3"});
  lying = Pcd("x y z", "4 4 4", "F F F", 1, "ascii") + "1 2 3\n";
  lying.replace(lying.find("POINTS 1"), 8, "POINTS 2");
  ExpectInputError(Run("info " + File("points.pcd", lying)),
                   {Path("points.pcd") + ":7:", "POINTS 2 but WIDTH * HEIGHT = 1 * 1 = 1"});
}

TEST_F(BadInputsCli, BadFootSizes) {
  const std::string patch = " --patch " + File("p.json", kPlane);
  for (const std::string foot : {"rect:-0.2x0.1", "rect:0x0.1", "rect:nanx0.1", "sphere:0",
                                 "sphere:-1", "sphere:nan", "sphere:inf", "ball:1"}) {
    ExpectInputError(Run("contact" + patch + " --foot " + foot), {foot});
  }
}

TEST_F(BadInputsCli, PatchesAtTheLimitsOfValidity) {
  auto patch = [](const std::string& surface, const std::string& boundary, const std::string& k,
                  const std::string& d) {
    return R"({"surface": ")" + surface + R"(", "boundary": ")" + boundary + R"(", "k": )" + k +
           R"(, "d": )" + d + R"(, "r": [0, 0, 0], "t": [0, 0, 0]})";
  };
  const std::string foot = " --foot sphere:0.01";
  // |k| d = 1 exactly: a full hemisphere / half-cylinder, accepted; beyond it, rejected.
  EXPECT_EQ(
      Run("contact --patch " + File("a.json", patch("sphere", "circle", "[-4]", "[0.25]")) + foot)
          .exit_code,
      0);
  EXPECT_EQ(Run("contact --patch " +
                File("b.json", patch("cylinder", "rectangle", "[4]", "[0.1, 0.25]")) + foot)
                .exit_code,
            0);
  ExpectInputError(Run("contact --patch " +
                       File("c.json", patch("sphere", "circle", "[-4]", "[0.2501]")) + foot),
                   {Path("c.json"), "|k| d = 1.0004", "|k| r <= 1"});
  // gamma near 0 and near pi/2 is valid; 0 and pi/2 are not.
  // Accepted: exit 0 or 1 (whether the ball fits the sliver is the analysis' answer).
  EXPECT_LE(
      Run("contact --patch " +
          File("d.json", patch("plane", "quad", "[0, 0]", "[0.1, 0.1, 0.1, 0.1, 1e-9]")) + foot)
          .exit_code,
      1);
  EXPECT_LE(Run("contact --patch " +
                File("e.json",
                     patch("plane", "quad", "[0, 0]", "[0.1, 0.1, 0.1, 0.1, 1.5707963267948963]")) +
                foot)
                .exit_code,
            1);
  ExpectInputError(Run("contact --patch " +
                       File("f.json", patch("plane", "quad", "[0, 0]",
                                            "[0.1, 0.1, 0.1, 0.1, 1.5707963267948966]")) +
                       foot),
                   {Path("f.json"), "d[4]", "gamma"});
  ExpectInputError(
      Run("contact --patch " +
          File("g.json", patch("plane", "quad", "[0, 0]", "[0.1, 0.1, 0.1, 0.1, 0]")) + foot),
      {Path("g.json"), "d[4]"});
  // Curvatures next to the type's rules: kx and ky a rounding apart are still elliptic; equal
  // ones are not (circular), nor is a zero one.
  EXPECT_EQ(Run("contact --patch " +
                File("h.json", patch("elliptic_paraboloid", "ellipse", "[2, 2.0000000000000004]",
                                     "[0.1, 0.08]")) +
                foot)
                .exit_code,
            0);
  ExpectInputError(
      Run("contact --patch " +
          File("i.json", patch("elliptic_paraboloid", "ellipse", "[2, 2]", "[0.1, 0.08]")) + foot),
      {Path("i.json"), "k"});
  ExpectInputError(
      Run("contact --patch " +
          File("j.json", patch("hyperbolic_paraboloid", "ellipse", "[2, 0]", "[0.1, 0.08]")) +
          foot),
      {Path("j.json"), "k"});
}

TEST_F(BadInputsCli, YawsExactlyAtIntervalEnds) {
  // A sole the size of the rectangle fits at yaw 0 and pi only (degenerate intervals).
  const std::string patch = " --patch " + File("p.json", kPlane) + " --foot rect:0.3x0.16";
  for (const std::string yaw : {"0", "3.141592653589793", "6.283185307179586"}) {
    const test::CommandResult r = Run("contact" + patch + " --yaw " + yaw);
    EXPECT_EQ(r.exit_code, 0) << yaw << ": " << r.out;
  }
  const test::CommandResult off = Run("contact" + patch + " --yaw 0.001");
  EXPECT_EQ(off.exit_code, 1) << off.out;
  EXPECT_NE(off.out.find("outside the valid yaw intervals"), std::string::npos) << off.out;
}

TEST_F(BadInputsCli, UnknownJsonFieldsAreKeptWrongTypesAndMalformedJsonAreErrors) {
  const std::string extra = R"({"patches": [{"surface": "plane", "boundary": "circle",
      "k": [0, 0], "d": [0.2], "r": [0, 0, 0], "t": [0, 0, 0], "colour": "red", "id": 7}],
      "producer": "me"})";
  EXPECT_EQ(Run("contact --patch " + File("extra.json", extra) + " --foot sphere:0.05").exit_code,
            0);
  const std::string wrong = R"({"patches": [{"surface": "plane", "boundary": "circle",
      "k": [0, "abc"], "d": [0.2], "r": [0, 0, 0], "t": [0, 0, 0]}]})";
  ExpectInputError(Run("contact --patch " + File("wrong.json", wrong) + " --foot sphere:0.05"),
                   {Path("wrong.json"), R"(patches[0].k[1] = "abc": must be a number)"});
  const std::string missing = R"([{"surface": "plane", "boundary": "circle", "k": [0, 0],
      "d": [0.2], "r": [0, 0, 0]}])";
  ExpectInputError(Run("contact --patch " + File("missing.json", missing) + " --foot sphere:0.05"),
                   {Path("missing.json"), "[0].t = (missing)"});
  ExpectInputError(
      Run("contact --patch " + File("broken.json", "{\"patches\": [") + " --foot sphere:0.05"),
      {Path("broken.json") + ": malformed JSON at byte"});
}

TEST_F(BadInputsCli, MalformedConfigFiles) {
  // foothold run reads the config before the cloud, so none is needed to see its errors.
  const auto run = [this](const std::string& config) {
    return Run("run " + Path("none.pcd") + " --foot rect:0.2x0.1 --config " + config);
  };
  ExpectInputError(run(File("syntax.yaml", "seed_count: 3\nup: [0, 0, 1\n")),
                   {Path("syntax.yaml") + ":3: end of sequence flow not found"});
  ExpectInputError(run(File("list.yaml", "- 1\n- 2\n")),
                   {Path("list.yaml") + ":1: must be a mapping of keys to values"});
  ExpectInputError(run(File("unknown.yaml", "seed_count: 3\nradius: 0.1\n")),
                   {Path("unknown.yaml") + ":2: key 'radius': unknown key"});
  ExpectInputError(run(File("type.yaml", "fit:\n  max_points: many\n")),
                   {Path("type.yaml") + ":2: key 'fit.max_points': 'many' must be an integer"});
  ExpectInputError(run(File("rule.yaml", "max_slope_deg: 120\n")),
                   {Path("rule.yaml") + ": max_slope_deg = 120: must be in (0, 90] (degrees)"});
  ExpectInputError(run(File("foot.yaml", "foot: box:1\n")),
                   {Path("foot.yaml") + ":1: key 'foot': foot = \"box:1\""});
  ExpectInputError(run(File("binary.yaml", std::string("\0\xff\xfe", 3))), {Path("binary.yaml")});
  ExpectInputError(run(Path("missing.yaml")), {Path("missing.yaml") + ": cannot open"});
}

}  // namespace
}  // namespace foothold
