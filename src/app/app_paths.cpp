#include "app_paths.h"

#include <cstdlib>
#include <filesystem>

namespace rcvsim {

namespace fs = std::filesystem;

AppPaths findAppPaths() {
  AppPaths paths{RCVSIM_SOURCE_DIR "/assets", RCVSIM_SOURCE_DIR "/scenarios",
                 RCVSIM_SOURCE_DIR "/courses"};
  std::error_code ec;
  // Linux names the running executable here, wherever it was started from
  const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
  const fs::path share = executable.parent_path().parent_path() / "share" / "rcvsim";
  if (!ec && fs::is_directory(share / "assets", ec)) {
    paths.assets = (share / "assets").string();
    paths.scenarios = (share / "scenarios").string();
    paths.courses = (share / "courses").string();
  }
  if (const char* assets = std::getenv("RCVSIM_ASSETS")) paths.assets = assets;
  return paths;
}

}  // namespace rcvsim
