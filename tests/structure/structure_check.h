// Architecture rules of the source tree, checked by reading the files: which module may include
// and link which, where third-party headers may appear, unique header names and function length.
// Every check scans only <root>/src and <root>/include, so planted trees elsewhere stay out.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace rcvsim::structure {

/// One broken rule at one place in the tree.
struct Violation {
  /// Path relative to the scanned root, with '/' separators.
  std::string file;
  /// 1-based line the problem is on (1 for a problem with the whole file).
  int line = 0;
  /// What is wrong and what would be allowed.
  std::string message;

  /// "file:line: message", the form compilers use, so editors can jump to it.
  std::string describe() const;
};

/// The longest function rule 5 accepts, in lines.
inline constexpr int kMaxFunctionLines = 80;

/// Rule 1: every #include "rcvsim/<m>/..." goes to a module the including module may use.
std::vector<Violation> checkIncludeDirection(const std::filesystem::path& root);

/// Rule 2: Bullet, GL/EGL, SDL, OpenAL and assimp headers only in their modules, never public.
std::vector<Violation> checkThirdPartyHeaders(const std::filesystem::path& root);

/// Rule 3: no two headers under src/ and include/ share a file name.
std::vector<Violation> checkUniqueHeaderNames(const std::filesystem::path& root);

/// Rule 4: src/ CMakeLists export no src folder and link only targets their module may use.
std::vector<Violation> checkCmakeTargets(const std::filesystem::path& root);

/// Rule 5: no function in src/ is longer than kMaxFunctionLines.
std::vector<Violation> checkFunctionLength(const std::filesystem::path& root);

}  // namespace rcvsim::structure
