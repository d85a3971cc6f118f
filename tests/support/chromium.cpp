#include "support/chromium.h"

#include "support/run_command.h"

namespace foothold::test {

std::string FindChromium() {
  const CommandResult which = RunCommand("command -v chromium");
  if (which.exit_code != 0 || which.out.empty()) return {};
  return which.out.substr(0, which.out.find('\n'));
}

std::string ChromiumCommand(const std::string& chromium, const std::filesystem::path& dir,
                            const std::string& action, const std::string& url) {
  return "timeout 120 " + chromium +
         " --headless=new --no-sandbox --disable-gpu --use-angle=swiftshader"
         " --enable-unsafe-swiftshader --no-first-run --user-data-dir=" +
         (dir / "profile").string() +
         " --window-size=800,600 --virtual-time-budget=5000 --enable-logging=stderr --v=0 " +
         action + " '" + url + "'";
}

}  // namespace foothold::test
