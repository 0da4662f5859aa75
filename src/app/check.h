// `rcvsim --check FILE...`: every file checked as what it is, without running anything.
#pragma once

#include <string>
#include <vector>

#include "app_paths.h"

namespace rcvsim {

/// What a file to check is, told from its content.
enum class FileKind { Scenario, Vehicle, Bindings, Script, Recording };

/// The kind of a file from its first bytes (a recording) or its top-level TOML keys.
FileKind fileKindOf(const std::string& text);
/// Checks each file, prints "ok" or "invalid" with every problem, and returns the exit status
/// (0 when all are valid, 2 when any is not).
int checkFiles(const std::vector<std::string>& paths, const AppPaths& app);

}  // namespace rcvsim
