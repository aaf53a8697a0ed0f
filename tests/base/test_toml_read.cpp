// base/toml_read.h: TOML nested past kMaxNesting (brackets, dotted keys, headers) is refused
// with one message; brackets and dots inside strings and comments, and floats, are not nesting.
#include <gtest/gtest.h>

#include <string>

#include "base/error.h"
#include "base/nesting.h"
#include "base/toml_read.h"

namespace evovox {
namespace {

std::string dotted(int parts) {
  std::string key = "a";
  for (int i = 1; i < parts; ++i) key += ".a";
  return key;
}

std::string message_of(const std::string& text) {
  try {
    parse_toml(text, "t.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TomlRead, ADottedKeyPastTheLimitIsRefusedWithItsLine) {
  EXPECT_EQ(message_of("x = 1\n" + dotted(100000) + " = 1\n"), "t.toml: nested deeper than 64 levels (at line 2)");
  EXPECT_EQ(message_of("[" + dotted(100000) + "]\n"), "t.toml: nested deeper than 64 levels (at line 1)");
  EXPECT_EQ(message_of("x = {" + dotted(100000) + " = 1}\n"), "t.toml: nested deeper than 64 levels (at line 1)");
}

TEST(TomlRead, NestingIsCountedAcrossHeadersAndKeysAfterParsing) {
  // Each part below the limit, together past it: the parsed tables are counted.
  const std::string text = "[" + dotted(40) + "]\n" + dotted(40) + " = 1\n";
  EXPECT_EQ(message_of(text), "t.toml: nested deeper than 64 levels (at line 2)");
  EXPECT_EQ(message_of(dotted(kMaxNesting) + " = 1\n"), "");  // the root and 63 tables
  EXPECT_NE(message_of(dotted(kMaxNesting + 1) + " = 1\n"), "");
}

TEST(TomlRead, StringsCommentsAndFloatsAreNotNesting) {
  const std::string brackets(200, '[');
  const std::string dots = dotted(200);
  EXPECT_EQ(message_of("x = \"" + brackets + dots + "\"\n"), "");
  EXPECT_EQ(message_of("x = '" + brackets + "'\n"), "");
  EXPECT_EQ(message_of("x = \"\"\"\n" + brackets + "\n" + dots + "\"\"\"\"\n"), "");
  EXPECT_EQ(message_of("x = '''" + dots + "'''\n"), "");
  EXPECT_EQ(message_of("# " + brackets + dots + "\nx = 1\n"), "");
  EXPECT_EQ(message_of("\"a.b\".\"c\" = [1.5, 2.5e-3, 3.0]\n"), "");
}

}  // namespace
}  // namespace evovox
