// The foothold CLI's subcommands. Each file cmd_<name>.cpp defines one Register function that
// adds its subcommand to the app; the subcommand's callback only parses, calls the public API
// and writes the result. Errors propagate as exceptions to main(), which maps them to exit codes.
#pragma once

#include <CLI/CLI.hpp>

namespace foothold::cli {

/// Exit codes of the foothold CLI.
enum ExitCode : int {
  kSuccess = 0,
  kNoFoothold = 1,  ///< The run completed but found no foothold.
  kUsageError = 2,  ///< Bad command-line arguments.
  kInputError = 3,  ///< A file could not be read, or a value in it is invalid.
};

/// `foothold patch sample PATCH.json --out CLOUD [--points N] [--noise SIGMA] [--seed S]`:
/// a synthetic cloud of N points (default 1000) per patch, with Gaussian noise of SIGMA m along
/// the normal, written as ASCII PCD, PLY or XYZ (cmd_patch_sample.cpp).
void RegisterPatchSample(CLI::App& app);

}  // namespace foothold::cli
