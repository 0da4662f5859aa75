// The launcher's settings file: the defaults without one, what was saved read back, and a bad
// file an error naming its line and key, never a crash or a half-written file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "launcher_settings.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;

fs::path folder(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("rcvsim_settings_" + name);
  fs::remove_all(dir);
  return dir;
}

TEST(LauncherSettings, TheDefaultsWithoutAFileAndWhatWasSavedReadBack) {
  const fs::path dir = folder("round_trip");
  const std::string path = (dir / "config" / "rcvsim" / "settings.toml").string();
  Result<LauncherSettings> none = loadSettings(path);
  ASSERT_TRUE(none.ok()) << none.describeErrors();
  EXPECT_EQ(none->width, 1280);
  EXPECT_EQ(none->quality, "high");
  LauncherSettings changed;
  changed.volume = 0.4;
  changed.mute = true;
  changed.width = 1600;
  changed.height = 900;
  changed.quality = "low";
  ASSERT_TRUE(saveSettings(path, changed).ok());  // its folders are made
  Result<LauncherSettings> back = loadSettings(path);
  ASSERT_TRUE(back.ok()) << back.describeErrors();
  EXPECT_DOUBLE_EQ(back->volume, 0.4);
  EXPECT_TRUE(back->mute);
  EXPECT_EQ(back->width, 1600);
  EXPECT_EQ(back->height, 900);
  EXPECT_EQ(back->quality, "low");
}

TEST(LauncherSettings, ABadFileIsAnErrorNamingItsLineAndKey) {
  const fs::path dir = folder("bad");
  fs::create_directories(dir);
  const std::string path = (dir / "settings.toml").string();
  std::ofstream(path) << "volume = 0.5\nquality = \"ultra\"\nwidht = 1600\n";
  Result<LauncherSettings> bad = loadSettings(path);
  ASSERT_FALSE(bad.ok());
  const std::string errors = bad.describeErrors();
  EXPECT_NE(errors.find(path + ":2:"), std::string::npos) << errors;
  EXPECT_NE(errors.find("quality: is low, medium or high"), std::string::npos) << errors;
  EXPECT_NE(errors.find("widht: unknown key (did you mean `width`?)"), std::string::npos) << errors;
  std::ofstream(path) << "volume = [\n";
  EXPECT_FALSE(loadSettings(path).ok());
}

}  // namespace
}  // namespace rcvsim
