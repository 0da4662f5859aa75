// For fuzz targets whose loaders read files: the input written to a file in a scratch folder made
// once per process (and removed at exit), so every run reads what libFuzzer gave it.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace rcvsim::fuzz {

/// The process's scratch folder.
inline const std::filesystem::path& scratchFolder() {
  static const std::filesystem::path folder = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "rcvsim-fuzz-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) std::abort();
    return std::filesystem::path(pattern);
  }();
  // registered once the folder exists, so it runs before the folder's path is destroyed
  static const bool removed_at_exit =
      std::atexit([] { std::filesystem::remove_all(scratchFolder()); }) == 0;
  (void)removed_at_exit;
  return folder;
}

/// Writes `size` bytes at `data` to the file `name` in the scratch folder; returns its path.
inline std::string writeScratchFile(const std::string& name, const uint8_t* data, size_t size) {
  const std::filesystem::path path = scratchFolder() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path.string();
}

}  // namespace rcvsim::fuzz
