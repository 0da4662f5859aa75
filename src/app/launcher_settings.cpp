#include "launcher_settings.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "rcvsim/core/files.h"
#include "rcvsim/core/toml_reader.h"
#include "rcvsim/render/render_quality.h"

namespace rcvsim {

namespace {

// a settings file is a few lines
constexpr size_t kMaxSettingsBytes = 64 * 1024;

}  // namespace

std::string settingsPath() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && xdg[0] == '/')
    return std::string(xdg) + "/rcvsim/settings.toml";
  const char* home = std::getenv("HOME");
  return std::string(home && home[0] ? home : ".") + "/.config/rcvsim/settings.toml";
}

Result<LauncherSettings> loadSettings(const std::string& path) {
  LauncherSettings settings;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return settings;
  Result<std::string> text = readFileLimited(path, kMaxSettingsBytes, "settings file");
  if (!text) return text.errors();
  Result<toml::table> doc = parseToml(text.value(), path);
  if (!doc) return doc.errors();
  std::vector<Error> errors;
  TomlTable root(&doc.value(), "", path, errors);
  root.number("volume", settings.volume, 0.0, 1.0);
  root.boolean("mute", settings.mute);
  root.integer("width", settings.width, 320, 7680);
  root.integer("height", settings.height, 240, 4320);
  root.string("quality", settings.quality);
  if (!renderQualityOf(settings.quality)) root.fail("quality", "is low, medium or high");
  root.finish();
  if (!errors.empty()) return errors;
  return settings;
}

Status saveSettings(const std::string& path, const LauncherSettings& s) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  char text[256];
  std::snprintf(text, sizeof text,
                "# rcvsim's launcher settings, as its Settings screen keeps them\n"
                "volume = %.2f\nmute = %s\nwidth = %d\nheight = %d\nquality = \"%s\"\n",
                s.volume, s.mute ? "true" : "false", s.width, s.height, s.quality.c_str());
  return writeFileAtomically(path, text);
}

}  // namespace rcvsim
