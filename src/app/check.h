// `rcvsim --check FILE...`: every file checked as what it is, by the functions a run loads it
// with (run_inputs.h), without running anything.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "app_paths.h"
#include "rcvsim/core/result.h"

namespace rcvsim {

/// What a file to check is, told from its content and its name.
enum class FileKind { Scenario, Vehicle, Bindings, Script, Recording, Model, Heightmap, Course };

/// TOML text past this size is no file an instructor writes (a scenario's limit): it is checked
/// as a scenario, whose loader refuses it for its size.
inline constexpr size_t kMaxTomlKindBytes = size_t(4) << 20;

/// The kind of a file: a recording, a PNG or a glTF model by its first bytes or its extension;
/// TOML by its top-level keys (a script, a vehicle file, bindings; an empty file is bindings,
/// all defaults; anything else, or TOML that does not parse, a scenario).
FileKind fileKindOf(const std::string& path, const std::string& text);
/// What `path` is and what a run would make of it ("scenario: Training yard; builds in ..."),
/// or every problem a run would refuse it for, with the same messages.
Result<std::string> checkFile(const std::string& path, const AppPaths& app);
/// Checks each file, prints "ok" or "invalid" with every problem, and returns the exit status
/// (0 when all are valid, 2 when any is not).
int checkFiles(const std::vector<std::string>& paths, const AppPaths& app);

}  // namespace rcvsim
