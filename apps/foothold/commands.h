// The foothold CLI's subcommands. Each file cmd_<name>.cpp defines one Register function that
// adds its subcommand to the app; the subcommand's callback only parses, calls the public API
// and writes the result. Errors propagate as exceptions to main(), which maps them to exit codes;
// an outcome that is not an error (no foothold found) is reported with SetExitCode.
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

/// The exit code main() returns when the command line parsed and the subcommand's callback
/// returned normally; kSuccess unless the callback set another (exceptions take precedence).
inline ExitCode& CommandExitCode() {
  static ExitCode code = kSuccess;
  return code;
}
/// Called by a subcommand's callback to report an outcome, e.g. kNoFoothold.
inline void SetExitCode(ExitCode code) { CommandExitCode() = code; }

/// `foothold info CLOUD [--depth-scale S] [--intrinsics fx,fy,cx,cy] [--json]`: prints the
/// number of points and valid points, the organization, the bounds of the valid points (m), the
/// fields and the viewpoint of a .pcd, .ply or 16-bit depth .png.
void RegisterInfo(CLI::App& app);

/// `foothold patch sample PATCH.json --out CLOUD [--points N] [--noise SIGMA] [--seed S]`:
/// a synthetic cloud of N points (default 1000) per patch, with Gaussian noise of SIGMA m along
/// the normal, written as binary PCD or PLY (cmd_patch_sample.cpp).
void RegisterPatchSample(CLI::App& app);

/// `foothold fit CLOUD [--seed X,Y,Z]... [--seeds N] [--radius R | --foot SPEC] [--whole]
/// [--surface S] [--boundary B] [--viewpoint X,Y,Z] [--out FILE]`: a patch fitted and validated
/// at each seed, as JSON {"cloud", "radius", "viewpoint", "patches": [...], "failed": [...]}
/// (fitting/fit_json.h; cmd_fit.cpp).
void RegisterFit(CLI::App& app);

/// `foothold contact --patch FILE --foot rect:LxW|sphere:R [--yaw RAD] [--heading X,Y,Z]
/// [--offset X,Y] [--cloud CLOUD]`: the contact analysis of every patch in FILE, as JSON on stdout
/// (cmd_contact.cpp).
void RegisterContact(CLI::App& app);

/// `foothold scene --out CLOUD [--truth TRUTH.json] [--seed S] [--width W --height H] [--exact]`:
/// the built-in rough terrain seen by a simulated Kinect-like depth camera, as an organized cloud
/// in the world frame (z up, m), and its ground truth as JSON; with `--walk N`, N frames of a
/// camera carried through it, in the sensor frame, with their trajectory (cmd_scene.cpp).
void RegisterScene(CLI::App& app);

/// `foothold run CLOUD... --foot SPEC [--seeds N | --seed X,Y,Z ...] [--radius R] [--up auto|X,Y,Z]
/// [--heading X,Y,Z] [--max-slope DEG] [--config FILE] [--out FILE] [--view FILE] [--png FILE]`:
/// the whole pipeline on each cloud, writing its patch map (pipeline/map_file.h; cmd_run.cpp);
/// the output names of a batch hold {stem}.
void RegisterRun(CLI::App& app);

/// `foothold evaluate MAP.json --truth TRUTH.json [--json OUT] [--max-slope DEG]
/// [--coverage-distance M]`: the map's stable footholds judged against the simulated scene's
/// truth (scene/truth_evaluation.h): precision and coverage (cmd_evaluate.cpp).
void RegisterEvaluate(CLI::App& app);

/// `foothold plan (MAP.json | CLOUD) --start X,Y,YAW [--start-z Z] --goal X,Y[,YAW]
/// [--robot ROBOT.yaml] [--foot SPEC] [--out PLAN.json]`: footsteps from the start to the goal
/// over a map file or a cloud fitted on demand (plan/footstep_planner.h; cmd_plan.cpp).
void RegisterPlan(CLI::App& app);

/// `foothold map CLOUD... --foot SPEC [--poses TRAJ.txt] [--match M] [--up X,Y,Z] [--region R]
/// [--out MAP.json] [--view FILE] [--png FILE]`: one world patch map from a sequence of posed
/// clouds (mapping/mapper.h; cmd_map.cpp).
void RegisterMap(CLI::App& app);

}  // namespace foothold::cli
