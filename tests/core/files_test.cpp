// Reading untrusted files with a limit, and writing outputs whole and never through a link.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rcvsim/core/files.h"

namespace rcvsim {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("rcvsim_files_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string contents(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Files, ReadsAWholeFileAndRefusesOneOverTheLimitBeforeReadingIt) {
  const fs::path dir = scratch("read");
  std::ofstream(dir / "a.txt") << "hello";
  Result<std::string> text = readFileLimited((dir / "a.txt").string(), 5);
  ASSERT_TRUE(text.ok()) << text.describeErrors();
  EXPECT_EQ(text.value(), "hello");
  Result<std::string> big = readFileLimited((dir / "a.txt").string(), 4, "scenario file");
  ASSERT_FALSE(big.ok());
  EXPECT_NE(big.errors()[0].message.find("more than the 4 allowed"), std::string::npos);
  EXPECT_FALSE(readFileLimited(dir.string(), 100).ok());  // a folder
  EXPECT_FALSE(readFileLimited((dir / "missing").string(), 100).ok());
}

TEST(Files, WritingOverALinkReplacesTheLinkAndLeavesItsTargetAlone) {
  const fs::path dir = scratch("link");
  std::ofstream(dir / "precious.txt") << "keep me";
  fs::create_symlink(dir / "precious.txt", dir / "out.json");
  ASSERT_TRUE(writeFileAtomically((dir / "out.json").string(), "{}").ok());
  EXPECT_EQ(contents(dir / "precious.txt"), "keep me");
  EXPECT_FALSE(fs::is_symlink(dir / "out.json"));
  EXPECT_EQ(contents(dir / "out.json"), "{}");
}

TEST(Files, AFileThatIsNotCommittedNeverAppears) {
  const fs::path dir = scratch("abandon");
  std::ofstream(dir / "run.wav") << "old";
  {
    Result<AtomicFile> file = AtomicFile::open((dir / "run.wav").string());
    ASSERT_TRUE(file.ok()) << file.describeErrors();
    ASSERT_TRUE(file->write("half a file").ok());
  }  // dropped: the run stopped before it finished
  EXPECT_EQ(contents(dir / "run.wav"), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
      << "no temporary file is left behind";
}

TEST(Files, APlantedLinkAtTheTemporaryNameIsNotFollowed) {
  const fs::path dir = scratch("planted");
  std::ofstream(dir / "victim.txt") << "keep me";
  fs::create_symlink(dir / "victim.txt", dir / ("out.png.tmp." + std::to_string(::getpid())));
  EXPECT_FALSE(writeFileAtomically((dir / "out.png").string(), "png").ok());
  EXPECT_EQ(contents(dir / "victim.txt"), "keep me");
}

TEST(Files, HeaderPatchedAtTheEndLandsWhereItWasWritten) {
  const fs::path dir = scratch("patch");
  Result<AtomicFile> file = AtomicFile::open((dir / "x.bin").string());
  ASSERT_TRUE(file.ok());
  ASSERT_TRUE(file->write("0000abcd").ok());
  ASSERT_TRUE(file->writeAt(0, "12").ok());
  ASSERT_TRUE(file->commit().ok());
  EXPECT_EQ(contents(dir / "x.bin"), "1200abcd");
}

}  // namespace
}  // namespace rcvsim
