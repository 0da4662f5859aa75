// The line-level TOML writer: a value changes where it is written and nothing else does.
#include "rcvsim/editor/toml_text.h"

#include <gtest/gtest.h>

namespace rcvsim {
namespace {

// a file as a person writes it: comments everywhere, keys in their own order
const std::string kHandWritten = R"(# Breach drill: written by hand.
name = "Drill"   # shown to the trainee
seed = 4

[spawn]
x = 0.0   # east
y = -6.0

# the panel to break
[[props]]
name = "panel"
kind = "wall"
x = 6.0
breakable = { material = "glass" }

[props.towable]
anchor = [1.0, 0.0, 0.3]

# the barrel the trainee must miss
[[props]]
name = "barrel"
kind = "barrel"
x = -3.0

[[objectives]]
kind = "reach_zone"
zone = { x = 12.0, y = 0.0, radius = 3.0 }  # the bay
)";

std::string set(const std::string& text, const char* path, const char* literal) {
  Result<std::string> out = setTomlValue(text, path, literal);
  EXPECT_TRUE(out) << out.describeErrors();
  return out ? out.value() : text;
}

TEST(TomlText, AValueIsReplacedWhereItIsWrittenAndItsCommentKept) {
  const std::string out = set(kHandWritten, "spawn.x", "2.5");
  EXPECT_NE(out.find("x = 2.5   # east\n"), std::string::npos) << out;
  // nothing else moved: the text is the old one with those three characters changed
  EXPECT_EQ(out.size(), kHandWritten.size());
  EXPECT_EQ(tomlValueText(out, "spawn.x"), "2.5");
  EXPECT_NE(set(kHandWritten, "name", "\"Drill 2\"").find("name = \"Drill 2\"   # shown"),
            std::string::npos);
}

TEST(TomlText, ANewKeyGoesAfterItsTablesLastKey) {
  const std::string out = set(kHandWritten, "props[1].yaw_deg", "90.0");
  EXPECT_NE(out.find("x = -3.0\nyaw_deg = 90.0\n"), std::string::npos) << out;
  EXPECT_EQ(tomlValueText(out, "props[1].yaw_deg"), "90.0");
  // the first prop's keys come before its sub-table
  const std::string first = set(kHandWritten, "props[0].mass", "0.0");
  EXPECT_NE(first.find("breakable = { material = \"glass\" }\nmass = 0.0\n\n[props.towable]"),
            std::string::npos)
      << first;
}

TEST(TomlText, AnInlineTableIsWrittenAgainWithItsNewKey) {
  const std::string out = set(kHandWritten, "props[0].breakable.threshold", "150.0");
  EXPECT_NE(out.find("breakable = { material = \"glass\", threshold = 150.0 }"), std::string::npos)
      << out;
  const std::string zone = set(kHandWritten, "objectives[0].zone.radius", "4.5");
  EXPECT_NE(zone.find("zone = { x = 12.0, y = 0.0, radius = 4.5 }  # the bay"), std::string::npos)
      << zone;
}

TEST(TomlText, MissingTablesAreMade) {
  const std::string env = set(kHandWritten, "environment.fog_density", "0.02");
  EXPECT_NE(env.find("\n[environment]\nfog_density = 0.02\n"), std::string::npos) << env;
  const std::string nested = set(kHandWritten, "props[1].breakable.material", "\"wood\"");
  EXPECT_NE(nested.find("x = -3.0\nbreakable = { material = \"wood\" }\n"), std::string::npos)
      << nested;
  const std::string root = set(kHandWritten, "time_limit_s", "300");
  EXPECT_NE(root.find("seed = 4\ntime_limit_s = 300\n"), std::string::npos) << root;
}

TEST(TomlText, KeysAndEntriesAreRemovedWithTheirLinesOnly) {
  Result<std::string> out = removeTomlKey(kHandWritten, "spawn.y");
  ASSERT_TRUE(out) << out.describeErrors();
  EXPECT_EQ(out->find("y = -6.0"), std::string::npos);
  EXPECT_NE(out->find("x = 0.0   # east\n\n# the panel"), std::string::npos) << out.value();
  Result<std::string> inline_key = removeTomlKey(kHandWritten, "objectives[0].zone.y");
  ASSERT_TRUE(inline_key);
  EXPECT_NE(inline_key->find("zone = { x = 12.0, radius = 3.0 }  # the bay"), std::string::npos);
  // the first prop goes with its sub-table and the comment above it; the next one's stays
  Result<std::string> entry = removeTomlEntry(kHandWritten, "props", 0);
  ASSERT_TRUE(entry) << entry.describeErrors();
  EXPECT_EQ(entry->find("panel"), std::string::npos) << entry.value();
  EXPECT_EQ(entry->find("anchor"), std::string::npos) << entry.value();
  EXPECT_NE(
      entry->find("y = -6.0\n\n# the barrel the trainee must miss\n[[props]]\nname = \"barrel\""),
      std::string::npos)
      << entry.value();
  EXPECT_EQ(tomlEntryCount(entry.value(), "props"), 1u);
}

TEST(TomlText, AnEntryIsAddedAfterItsArraysLast) {
  Result<std::string> out =
      appendTomlEntry(kHandWritten, "props", {{"name", "\"crate_1\""}, {"kind", "\"crate\""}});
  ASSERT_TRUE(out) << out.describeErrors();
  EXPECT_NE(
      out->find("x = -3.0\n\n[[props]]\nname = \"crate_1\"\nkind = \"crate\"\n\n[[objectives]]"),
      std::string::npos)
      << out.value();
  EXPECT_EQ(tomlEntryCount(out.value(), "props"), 3u);
  Result<std::string> first = appendTomlEntry(kHandWritten, "debris", {{"count", "10"}});
  ASSERT_TRUE(first);
  EXPECT_EQ(tomlValueText(first.value(), "debris[0].count"), "10");
}

TEST(TomlText, BadPathsAreRefusedByName) {
  EXPECT_FALSE(setTomlValue(kHandWritten, "props[7].x", "1.0"));
  EXPECT_FALSE(setTomlValue(kHandWritten, "name.x", "1.0"));
  EXPECT_FALSE(setTomlValue(kHandWritten, "props[x].x", "1.0"));
  EXPECT_FALSE(setTomlValue("a = [", "a", "1"));
  const std::string inline_array = "props = [{ name = \"a\" }]\n";
  Result<std::string> appended = appendTomlEntry(inline_array, "props", {{"name", "\"b\""}});
  ASSERT_FALSE(appended);
  EXPECT_NE(appended.describeErrors().find("[[props]]"), std::string::npos);
}

TEST(TomlText, NumbersReadBackAsTheSameFloat) {
  EXPECT_EQ(tomlNumber(2.0), "2.0");
  EXPECT_EQ(tomlNumber(-0.125), "-0.125");
  EXPECT_EQ(tomlNumber(1e-5), "0.0");
  EXPECT_EQ(tomlNumbers({1, 2.5}), "[1.0, 2.5]");
  EXPECT_EQ(tomlString("a \"b\"\n"), "\"a \\\"b\\\"\\n\"");
  // what an instructor types: a value as it is, a bare word as a string
  EXPECT_EQ(tomlLiteral("2.5"), "2.5");
  EXPECT_EQ(tomlLiteral("[1, 2]"), "[1, 2]");
  EXPECT_EQ(tomlLiteral("{}"), "{}");
  EXPECT_EQ(tomlLiteral("glass"), "\"glass\"");
  EXPECT_EQ(tomlLiteral("1 2"), "\"1 2\"");
  EXPECT_EQ(tomlLiteral("x\ny = 3"), "\"x\\ny = 3\"");
}

}  // namespace
}  // namespace rcvsim
