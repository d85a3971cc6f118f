// Headless Chromium for the viewer's end-to-end tests (Debian's chromium, installed by
// scripts/setup.sh).
#pragma once

#include <filesystem>
#include <string>

#include "support/test_data.h"

namespace foothold::test {

/// The path of `chromium`, or empty when it is not installed.
std::string FindChromium();

/// A headless Chromium command with software WebGL on `url` (an 800 x 600 window, 5 s of virtual
/// time, console messages on stderr), its profile in `dir`; `action` is e.g. "--dump-dom" or
/// "--screenshot=FILE".
std::string ChromiumCommand(const std::string& chromium, const std::filesystem::path& dir,
                            const std::string& action, const std::string& url);

}  // namespace foothold::test

/// Declares `var` = FindChromium(); skips the test when Chromium is missing, or fails it where
/// the environment requires everything (FOOTHOLD_REQUIRE_REAL_DATA, as in CI).
#define FOOTHOLD_REQUIRE_CHROMIUM(var)                              \
  const std::string var = ::foothold::test::FindChromium();         \
  if (var.empty()) {                                                \
    if (::foothold::test::RealDataRequired()) {                     \
      FAIL() << "chromium is missing (run scripts/setup.sh)";       \
    }                                                               \
    GTEST_SKIP() << "chromium not installed: run scripts/setup.sh"; \
  }
