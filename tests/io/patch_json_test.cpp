#include "foothold/io/patch_json.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/common/error.h"
#include "support/random_patch.h"
#include "support/test_data.h"

namespace foothold {
namespace {

using nlohmann::json;

// Bit-for-bit equality of every parameter (== would call -0.0 and 0.0 equal).
void ExpectIdentical(const Patch& a, const Patch& b) {
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  EXPECT_EQ(a.surface(), b.surface());
  EXPECT_EQ(a.boundary().type(), b.boundary().type());
  ASSERT_EQ(a.CurvatureList().size(), b.CurvatureList().size());
  for (std::size_t i = 0; i < a.CurvatureList().size(); ++i) {
    EXPECT_EQ(bits(a.CurvatureList()[i]), bits(b.CurvatureList()[i])) << "k[" << i << "]";
  }
  ASSERT_EQ(a.boundary().parameters().size(), b.boundary().parameters().size());
  for (std::size_t i = 0; i < a.boundary().parameters().size(); ++i) {
    EXPECT_EQ(bits(a.boundary().parameters()[i]), bits(b.boundary().parameters()[i]))
        << "d[" << i << "]";
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(bits(a.pose().r()(i)), bits(b.pose().r()(i))) << "r[" << i << "]";
    EXPECT_EQ(bits(a.pose().t()(i)), bits(b.pose().t()(i))) << "t[" << i << "]";
  }
}

// A valid patch object to break field by field.
json ValidPlane() {
  return json::parse(R"({"surface": "plane", "boundary": "quad", "k": [0, 0],
                         "d": [0.1, 0.2, 0.15, 0.12, 0.7], "r": [0.1, 0.2, 0.3], "t": [1, 2, 3]})");
}

std::string InvalidMessage(const json& j, std::string_view path) {
  try {
    PatchFromJson(j, path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no std::invalid_argument>";
}

std::string ParseMessage(const std::string& text, const std::string& source = "test.json") {
  try {
    ParsePatches(text, source);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "<no foothold::ParseError>";
}

TEST(PatchJson, WritesTheDocumentedFields) {
  const Patch sphere(SurfaceType::kSphere, {-2.5, -2.5}, Boundary::Circle(0.2),
                     Pose(Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(1, 2, 3)));
  const json j = PatchToJson(sphere);
  EXPECT_EQ(j.size(), 6u);
  EXPECT_EQ(j["surface"], "sphere");
  EXPECT_EQ(j["boundary"], "circle");
  EXPECT_EQ(j["k"], json::array({-2.5}));  // one curvature for a sphere
  EXPECT_EQ(j["d"], json::array({0.2}));
  EXPECT_EQ(j["r"], json::array({0.1, 0.0, 0.0}));
  EXPECT_EQ(j["t"], json::array({1.0, 2.0, 3.0}));
  const Patch cyl(SurfaceType::kCylindricParaboloid, {3.0, 0.0}, Boundary::Rectangle(0.2, 0.1),
                  Pose());
  EXPECT_EQ(PatchToJson(cyl)["k"], json::array({3.0, 0.0}));  // kept as given
}

TEST(PatchJson, AllTenTypesRoundTripBitExactly) {
  std::mt19937_64 rng(61);
  int count = 0;
  for (const Patch& p : test::RandomPatches(30, rng)) {
    // Through the JSON value, and through text.
    ExpectIdentical(PatchFromJson(PatchToJson(p)), p);
    const std::string text = PatchToJson(p).dump();
    ExpectIdentical(PatchFromJson(json::parse(text)), p);
    ++count;
  }
  EXPECT_EQ(count, 300);
}

TEST(PatchJson, DoublesRoundTripExactlyThroughText) {
  // The default double printing is the shortest round-trip form: check hard cases too.
  std::mt19937_64 rng(62);
  std::uniform_int_distribution<std::uint64_t> any;
  std::vector<double> values = {0.1,
                                -0.0,
                                1.0 / 3.0,
                                M_PI,
                                std::nextafter(1.0, 2.0),
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::lowest(),
                                123456789012345678.0,
                                5e-324,
                                2.2250738585072009e-308};
  while (values.size() < 20000) {
    const double x = std::bit_cast<double>(any(rng));
    if (std::isfinite(x)) values.push_back(x);
  }
  for (double x : values) {
    const json back = json::parse(json(x).dump());
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back.get<double>()), std::bit_cast<std::uint64_t>(x))
        << json(x).dump();
  }
  // And inside a patch: every parameter a "hard" double.
  const Pose X(Eigen::Vector3d(1.0 / 3.0, -0.0, 5e-324),
               Eigen::Vector3d(1e300, -2.2250738585072009e-308, 0.1));
  const Patch p(SurfaceType::kHyperbolicParaboloid, {1.0 / 7.0, -1e-200},
                Boundary::Ellipse(0.1, 1.0 / 9.0), X);
  ExpectIdentical(PatchFromJson(json::parse(PatchToJson(p).dump(2))), p);
}

TEST(PatchJson, ExtraFieldsAreKept) {
  json j = ValidPlane();
  j["id"] = 17;
  j["residual"] = 0.0012;
  j["meta"] = {{"source", "kinect"}, {"tags", {"rock", "dry"}}};
  const PatchRecord record = PatchRecordFromJson(j);
  EXPECT_EQ(record.extra.size(), 3u);
  EXPECT_EQ(record.extra["id"], 17);
  EXPECT_EQ(record.extra["meta"]["tags"][1], "dry");
  EXPECT_EQ(PatchRecordToJson(record), j);
  // A patch field in extra is refused rather than silently overwritten.
  PatchRecord bad = record;
  bad.extra["k"] = {1, 2};
  try {
    PatchRecordToJson(bad);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("extra.k"), std::string::npos) << e.what();
  }
  bad.extra = 5;
  EXPECT_THROW(PatchRecordToJson(bad), std::invalid_argument);
  bad.extra = nullptr;  // null is an empty extra
  EXPECT_EQ(PatchRecordToJson(bad), ValidPlane());
}

TEST(PatchJson, FileLayoutsAndTopLevelExtraRoundTrip) {
  const json one = ValidPlane();
  json two = ValidPlane();
  two["surface"] = "circular_paraboloid";
  two["boundary"] = "circle";
  two["k"] = {-4, -4};
  two["d"] = {0.2};
  two["id"] = "b";

  const PatchFile single = ParsePatches(one.dump(), "single.json");
  ASSERT_EQ(single.patches.size(), 1u);
  EXPECT_TRUE(single.extra.empty());

  const PatchFile array = ParsePatches(json::array({one, two}).dump(), "array.json");
  ASSERT_EQ(array.patches.size(), 2u);
  EXPECT_EQ(array.patches[1].patch.surface(), SurfaceType::kCircularParaboloid);
  EXPECT_EQ(array.patches[1].extra["id"], "b");

  const json wrapped = {{"patches", {one, two}}, {"frame", "map"}, {"stamp", 12.5}};
  const PatchFile file = ParsePatches(wrapped.dump(), "wrapped.json");
  ASSERT_EQ(file.patches.size(), 2u);
  EXPECT_EQ(file.extra, (json{{"frame", "map"}, {"stamp", 12.5}}));
  EXPECT_EQ(json::parse(FormatPatches(file)), wrapped);

  EXPECT_TRUE(ParsePatches("[]", "empty.json").patches.empty());
  EXPECT_TRUE(ParsePatches(R"({"patches": []})", "empty.json").patches.empty());

  // Writing and reading a file.
  const std::filesystem::path dir = test::MakeTempDir("patch_json");
  const std::filesystem::path path = dir / "patches.json";
  std::mt19937_64 rng(63);
  PatchFile random;
  random.extra = {{"note", "random"}};
  for (const Patch& p : test::RandomPatches(3, rng))
    random.patches.push_back({p, {{"n", random.patches.size()}}});
  WritePatches(path, random);
  const PatchFile back = ReadPatches(path);
  ASSERT_EQ(back.patches.size(), random.patches.size());
  for (std::size_t i = 0; i < back.patches.size(); ++i) {
    ExpectIdentical(back.patches[i].patch, random.patches[i].patch);
    EXPECT_EQ(back.patches[i].extra, random.patches[i].extra);
  }
  EXPECT_EQ(back.extra, random.extra);
  std::filesystem::remove_all(dir);

  PatchFile reserved;
  reserved.extra = {{"patches", 1}};
  EXPECT_THROW(FormatPatches(reserved), std::invalid_argument);
}

TEST(PatchJson, MissingAndWrongTypedFieldsNameThePath) {
  for (const char* key : {"surface", "boundary", "k", "d", "r", "t"}) {
    json j = ValidPlane();
    j.erase(key);
    const std::string m = InvalidMessage(j, "patches[3]");
    EXPECT_NE(m.find(std::string("patches[3].") + key + " = (missing)"), std::string::npos) << m;
    EXPECT_NE(m.find("required"), std::string::npos) << m;
  }
  struct Case {
    const char* key;
    json value;
    std::string expected;
  };
  const Case cases[] = {
      {"surface", 5, "patches[3].surface = 5: must be a string"},
      {"surface", "torus", "patches[3].surface = \"torus\": must be one of"},
      {"boundary", json::array(), "patches[3].boundary = []: must be a string"},
      {"boundary", "square", "patches[3].boundary = \"square\": must be one of"},
      {"k", "flat", "patches[3].k = \"flat\": must be an array of numbers"},
      {"k", {0, "abc"}, "patches[3].k[1] = \"abc\": must be a number"},
      {"k", {true, 0}, "patches[3].k[0] = true: must be a number"},
      {"k", {0, nullptr}, "patches[3].k[1] = null: must be a number"},
      {"k", {0}, "patches[3].k.size = 1: a plane takes 2 curvatures"},
      {"k", {0, 0, 0}, "patches[3].k.size = 3"},
      {"k", {1, 0}, "patches[3]: k = [1, 0]: a plane has k = [0, 0]"},
      {"d", {0.1, 0.2}, "patches[3].d.size = 2: a quad boundary takes 5 values"},
      {"d", {0.1, 0.2, -0.125, 0.12, 0.7}, "patches[3].d[2] = -0.125: must be a finite length > 0"},
      {"d", {0.1, 0.2, 0.15, 0.12, 1.6}, "patches[3].d[4] = 1.6"},
      {"d", {0.1, {1}, 0.15, 0.12, 0.7}, "patches[3].d[1] = [1]: must be a number"},
      {"r", {0.1, 0.2}, "patches[3].r.size = 2: must have 3 values (rotation vector, rad)"},
      {"r", {0.1, 0.2, "x"}, "patches[3].r[2] = \"x\": must be a number"},
      {"t", {{"x", 1}}, "patches[3].t = {\"x\":1}: must be an array of numbers"},
      {"t", {1, 2}, "patches[3].t.size = 2: must have 3 values (translation, m)"},
      {"t", 3, "patches[3].t = 3: must be an array of numbers"},
      {"t", {1, 2, false}, "patches[3].t[2] = false: must be a number"},
  };
  for (const Case& c : cases) {
    json j = ValidPlane();
    j[c.key] = c.value;
    const std::string m = InvalidMessage(j, "patches[3]");
    EXPECT_NE(m.find(c.expected), std::string::npos) << "got: " << m << "\nwanted: " << c.expected;
  }
  // Not an object at all.
  EXPECT_NE(InvalidMessage(json(5), "patches[0]").find("patches[0] = 5: must be a JSON object"),
            std::string::npos);
  EXPECT_NE(InvalidMessage(json::array(), "").find("patch = []: must be a JSON object"),
            std::string::npos);
  // The root's fields are named plainly.
  json j = ValidPlane();
  j["k"] = {0, "abc"};
  EXPECT_NE(InvalidMessage(j, "").find("k[1] = \"abc\": must be a number"), std::string::npos);
}

TEST(PatchJson, InvalidCombinationsNameThePatch) {
  struct Case {
    std::string text;
    std::string expected;
  };
  const Case cases[] = {
      {R"({"surface": "sphere", "boundary": "circle", "k": [6], "d": [0.2], "r": [0,0,0], "t": [0,0,0]})",
       "patches[1]: |k| d = 1.2"},
      {R"({"surface": "sphere", "boundary": "circle", "k": [1, 1], "d": [0.2], "r": [0,0,0], "t": [0,0,0]})",
       "patches[1].k.size = 2: a sphere takes 1 curvature [k]"},
      {R"({"surface": "cylinder", "boundary": "rectangle", "k": [0], "d": [0.2, 0.1], "r": [0,0,0], "t": [0,0,0]})",
       "patches[1]: k = [0, 0]"},
      {R"({"surface": "elliptic_paraboloid", "boundary": "circle", "k": [1, 2], "d": [0.2], "r": [0,0,0], "t": [0,0,0]})",
       "patches[1]: boundary = circle: a elliptic_paraboloid patch cannot have this boundary"},
      {R"({"surface": "elliptic_paraboloid", "boundary": "ellipse", "k": [1, -2], "d": [0.2, 0.1], "r": [0,0,0], "t": [0,0,0]})",
       "patches[1]: k = [1, -2]: an elliptic paraboloid"},
  };
  for (const Case& c : cases) {
    const std::string m = InvalidMessage(json::parse(c.text), "patches[1]");
    EXPECT_NE(m.find(c.expected), std::string::npos) << "got: " << m << "\nwanted: " << c.expected;
  }
}

TEST(PatchJson, MalformedTextNamesTheSourceAndByte) {
  const std::string m = ParseMessage(R"({"surface": "plane", "k": [0, 0,]})", "rocks.json");
  EXPECT_EQ(m.rfind("rocks.json: malformed JSON at byte 33", 0), 0u) << m;
  EXPECT_NE(ParseMessage("").find("test.json: malformed JSON at byte 1"), std::string::npos);
  EXPECT_NE(ParseMessage("[1, 2").find("malformed JSON at byte 6"), std::string::npos)
      << ParseMessage("[1, 2");
  // The parser reads the token "tra" before it fails.
  EXPECT_NE(ParseMessage("{} trailing").find("malformed JSON at byte 6"), std::string::npos)
      << ParseMessage("{} trailing");
  EXPECT_NE(ParseMessage("[1e999]").find("test.json: invalid JSON"), std::string::npos);
}

TEST(PatchJson, InvalidFileContentIsAParseErrorWithThePath) {
  json bad = ValidPlane();
  bad["k"] = {0, "abc"};
  const json wrapped = {{"patches", {ValidPlane(), ValidPlane(), ValidPlane(), bad}}};
  EXPECT_EQ(ParseMessage(wrapped.dump(), "map.json"),
            "map.json: patches[3].k[1] = \"abc\": must be a number");
  EXPECT_EQ(ParseMessage(json::array({ValidPlane(), bad}).dump(), "a.json"),
            "a.json: [1].k[1] = \"abc\": must be a number");
  EXPECT_EQ(ParseMessage(bad.dump(), "one.json"), "one.json: k[1] = \"abc\": must be a number");
  EXPECT_NE(
      ParseMessage(R"({"patches": 5})").find("test.json: patches = 5: must be an array of patches"),
      std::string::npos);
  EXPECT_NE(ParseMessage("[3]").find("test.json: [0] = 3: must be a JSON object"),
            std::string::npos);
  EXPECT_NE(ParseMessage("42").find("test.json: the top level = 42: must be a patch object"),
            std::string::npos);
  EXPECT_NE(ParseMessage(R"({"id": 3})").find("test.json: surface = (missing)"), std::string::npos);
}

TEST(PatchJson, UnreadableFilesAreParseErrors) {
  const std::filesystem::path dir = test::MakeTempDir("patch_json_missing");
  try {
    ReadPatches(dir / "nope.json");
    FAIL() << "no throw";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.json: cannot open"), std::string::npos) << e.what();
  }
  EXPECT_THROW(WritePatches(dir / "no_such_dir" / "x.json", PatchFile{}), std::runtime_error);
  std::filesystem::remove_all(dir);
}

// Every ```json block of docs/patch-json.md parses, and together they show all 10 types.
TEST(PatchJson, EveryExampleInTheDocParses) {
  const std::filesystem::path doc = test::SourceDir() / "docs" / "patch-json.md";
  std::ifstream in(doc);
  ASSERT_TRUE(in) << doc;
  std::vector<std::string> blocks;
  std::string line;
  std::string block;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!inside && line == "```json") {
      inside = true;
      block.clear();
    } else if (inside && line == "```") {
      inside = false;
      blocks.push_back(block);
    } else if (inside) {
      block += line + "\n";
    }
  }
  EXPECT_FALSE(inside) << "unterminated ```json block";
  ASSERT_GE(blocks.size(), 10u);
  std::vector<std::pair<SurfaceType, BoundaryType>> seen;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    PatchFile file;
    ASSERT_NO_THROW(file = ParsePatches(blocks[i], "docs/patch-json.md block " + std::to_string(i)))
        << blocks[i];
    for (const PatchRecord& r : file.patches)
      seen.emplace_back(r.patch.surface(), r.patch.boundary().type());
  }
  for (const test::PatchCombo& c : test::AllPatchCombos()) {
    bool found = false;
    for (const auto& [s, b] : seen) found |= s == c.surface && b == c.boundary;
    EXPECT_TRUE(found) << "no example of " << ToString(c.surface) << " with "
                       << ToString(c.boundary);
  }
}

}  // namespace
}  // namespace foothold
