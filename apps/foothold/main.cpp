#include <exception>
#include <iostream>
#include <stdexcept>

#include "commands.h"
#include "foothold/common/error.h"
#include "foothold/common/version.h"

int main(int argc, char** argv) {
  using foothold::cli::ExitCode;
  CLI::App app{"foothold: where a legged robot can put its feet, from a point cloud"};
  app.set_version_flag("--version", std::string(foothold::Version()));
  foothold::cli::RegisterInfo(app);
  foothold::cli::RegisterPatchSample(app);
  foothold::cli::RegisterFit(app);
  foothold::cli::RegisterContact(app);
  foothold::cli::RegisterScene(app);
  foothold::cli::RegisterRun(app);
  foothold::cli::RegisterEvaluate(app);
  foothold::cli::RegisterPlan(app);
  foothold::cli::RegisterMap(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? ExitCode::kSuccess : ExitCode::kUsageError;
  } catch (const foothold::ParseError& e) {
    std::cerr << "foothold: " << e.what() << "\n";
    return ExitCode::kInputError;
  } catch (const std::invalid_argument& e) {
    std::cerr << "foothold: " << e.what() << "\n";
    return ExitCode::kInputError;
  } catch (const std::exception& e) {
    std::cerr << "foothold: " << e.what() << "\n";
    return ExitCode::kInputError;
  }
  return foothold::cli::CommandExitCode();
}
