// Edits TOML text as a person wrote it: a value is replaced where it is written, a key is added
// beside its table's other keys, an entry is added after its array's last one, and every
// comment, blank line and key order outside the edit stays as it was. Paths name a value by
// its tables: "spawn.x", "props[2].size", "objectives[0].zone.radius" (arrays of tables by
// their index from 0).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rcvsim/core/result.h"

namespace rcvsim {

/// A key and its value as TOML writes it ("x", "2.5"; "kind", "\"barrel\"").
using TomlKeyValue = std::pair<std::string, std::string>;

/// The value at `path` as written (its text from the file, quotes and brackets included); none
/// when the path is absent. The text must parse.
std::optional<std::string> tomlValueText(const std::string& text, std::string_view path);
/// The entries of the array of tables `array` ("props"); 0 when there is none.
size_t tomlEntryCount(const std::string& text, std::string_view array);

/// Sets `path` to `literal`, a TOML value as written. An existing value is replaced in place;
/// a new key goes after its table's last key (an inline table is written again with it); a
/// missing table on the way is made: a top-level one as a [header] at the end, a nested one as
/// an inline table. Errors name the path: a table that is not one, an index past the end.
Result<std::string> setTomlValue(const std::string& text, std::string_view path,
                                 std::string_view literal);
/// Removes the key at `path` with its line (or from its inline table); absent: unchanged.
Result<std::string> removeTomlKey(const std::string& text, std::string_view path);
/// Adds an entry to the array of tables `array`, after its last entry (at the end when it has
/// none), with these keys in this order.
Result<std::string> appendTomlEntry(const std::string& text, std::string_view array,
                                    const std::vector<TomlKeyValue>& keys);
/// Removes entry `index` of `array`: its header, keys and sub-tables, and the comment lines
/// right above its header.
Result<std::string> removeTomlEntry(const std::string& text, std::string_view array, size_t index);

/// A number as the editor writes it: up to three decimals, always with a decimal point, so it
/// reads back as the same float ("2.0", "-0.125").
std::string tomlNumber(double value);
/// A basic string, quoted and escaped.
std::string tomlString(std::string_view value);
/// What was typed into a field, as a TOML value: itself where it reads as one ("2.5",
/// "[1, 2]", "true", "\"glass\"", "{}"), else a string of it ("glass" reads "\"glass\"").
std::string tomlLiteral(std::string_view typed);
/// An array of numbers ("[1.0, 2.5, 0.3]").
std::string tomlNumbers(const std::vector<double>& values);

}  // namespace rcvsim
