// The node's parameters: defaults, every parameter read, and each rule's error naming it.
#include "node_options.h"

#include <map>
#include <stdexcept>
#include <string>
#include <variant>

#include <gtest/gtest.h>

#include "support/thrown_message.h"

namespace foothold::node {
namespace {

// A parameter server of a table; a value of another type is a type error, as in NodeIo.
class TableParams : public NodeParams {
 public:
  using Value = std::variant<std::string, int, double>;
  explicit TableParams(std::map<std::string, Value> table) : table_(std::move(table)) {}
  bool Get(const std::string& name, std::string* value) const override { return Read(name, value); }
  bool Get(const std::string& name, int* value) const override { return Read(name, value); }
  bool Get(const std::string& name, double* value) const override { return Read(name, value); }

 private:
  template <typename T>
  bool Read(const std::string& name, T* value) const {
    const auto it = table_.find(name);
    if (it == table_.end()) return false;
    if (!std::holds_alternative<T>(it->second)) {
      throw std::invalid_argument("~" + name + " is set but is not of the type it must be");
    }
    *value = std::get<T>(it->second);
    return true;
  }
  std::map<std::string, Value> table_;
};

TEST(NodeOptions, DefaultsWhenNothingIsSet) {
  const NodeOptions o = ReadNodeOptions(TableParams({}));
  EXPECT_EQ(o.cloud_topic, "points");
  EXPECT_EQ(o.config, "");
  EXPECT_EQ(o.foot, "");
  EXPECT_EQ(o.world_frame, "");
  EXPECT_EQ(o.mode, NodeMode::kFrames);
  EXPECT_EQ(o.every, 1);
  EXPECT_EQ(o.threads, 0);
  EXPECT_EQ(o.seeds, 0);
  EXPECT_EQ(o.region_m, 5.0);
  EXPECT_EQ(o.tf_timeout_s, 0.1);
  EXPECT_EQ(o.marker_resolution, 6);
}

TEST(NodeOptions, ReadsEveryParameter) {
  const NodeOptions o = ReadNodeOptions(TableParams({{"cloud_topic", std::string("/velodyne")},
                                                     {"config", std::string("a.yaml")},
                                                     {"foot", std::string("sphere:0.03")},
                                                     {"world_frame", std::string("odom")},
                                                     {"mode", std::string("map")},
                                                     {"every", 3},
                                                     {"threads", 2},
                                                     {"seeds", 120},
                                                     {"region_m", 7.5},
                                                     {"tf_timeout_s", 0.5},
                                                     {"marker_resolution", 3}}));
  EXPECT_EQ(o.cloud_topic, "/velodyne");
  EXPECT_EQ(o.config, "a.yaml");
  EXPECT_EQ(o.foot, "sphere:0.03");
  EXPECT_EQ(o.world_frame, "odom");
  EXPECT_EQ(o.mode, NodeMode::kMap);
  EXPECT_EQ(o.every, 3);
  EXPECT_EQ(o.threads, 2);
  EXPECT_EQ(o.seeds, 120);
  EXPECT_EQ(o.region_m, 7.5);
  EXPECT_EQ(o.tf_timeout_s, 0.5);
  EXPECT_EQ(o.marker_resolution, 3);
}

TEST(NodeOptions, EachRuleNamesItsParameter) {
  const std::pair<std::map<std::string, TableParams::Value>, std::string> cases[] = {
      {{{"mode", std::string("walk")}}, "~mode = walk: must be \"frames\" or \"map\""},
      {{{"mode", std::string("map")}}, "~world_frame = : must name the world frame"},
      {{{"cloud_topic", std::string("")}}, "~cloud_topic"},
      {{{"every", 0}}, "~every = 0: must be >= 1"},
      {{{"threads", -1}}, "~threads = -1"},
      {{{"seeds", -5}}, "~seeds = -5"},
      {{{"region_m", 0.0}}, "~region_m = 0"},
      {{{"tf_timeout_s", -0.1}}, "~tf_timeout_s = -0.1"},
      {{{"marker_resolution", 0}}, "~marker_resolution = 0: must be in [1, 64]"},
      {{{"every", 2.5}}, "~every is set but is not of the type"},
  };
  for (const auto& [table, expected] : cases) {
    const std::string message = test::ThrownMessage([&] { ReadNodeOptions(TableParams(table)); });
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace foothold::node
