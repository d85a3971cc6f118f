// A .bag named to the CLI: read where foothold is built with ROS 1 (tests/ros/ test that), or
// refused with the reason where it is not; either way, a missing bag is an input error.
#include <string>

#include <gtest/gtest.h>

#include "support/run_command.h"
#include "support/test_data.h"

namespace foothold {
namespace {

TEST(BagInputCli, ABagIsReadOrRefusedWithTheReason) {
  const std::string bag = (test::MakeTempDir("bag_input_cli") / "missing.bag").string();
  const test::CommandResult r = test::RunCommand(std::string("'") + FOOTHOLD_CLI_PATH + "' run '" +
                                                 bag + "' --topic /points --foot rect:0.2x0.1");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const bool read = r.err.find(bag + ": no such file") != std::string::npos;
  const bool refused =
      r.err.find(bag + ": a ROS 1 bag, and this foothold was built without ROS 1") !=
      std::string::npos;
  EXPECT_TRUE(read || refused) << r.err;
}

}  // namespace
}  // namespace foothold
