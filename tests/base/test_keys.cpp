// Key tables (base/keys.h): one declaration per key reads TOML, writes it back, lists and checks it.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "base/keys.h"

namespace evovox {
namespace {

struct Part {
  double speed = 1.5;
  std::array<int, 2> size = {1, 2};
};

struct Whole {
  int count = 3;
  std::string name = "x";
  Part part;
};

const KeyTable<Whole>& table() {
  static const KeyTable<Whole> t([] {
    std::vector<Key<Whole>> k = {
        int_key<Whole, int>(
            "count", [](Whole& w) -> int& { return w.count; }, 1, 10, "how many"),
        string_key<Whole>(
            "name", [](Whole& w) -> std::string& { return w.name; }, "what"),
    };
    const std::vector<Key<Part>> part = {
        num_key<Part>(
            "speed", [](Part& p) -> double& { return p.speed; }, positive(), "m/s"),
        numbers_key<Part, std::array<int, 2>>(
            "size", [](Part& p) -> std::array<int, 2>& { return p.size; }, closed(1, 9), "cells", true),
    };
    for (Key<Whole>& n : nested_keys<Whole, Part>(part, "part", [](Whole& w) -> Part& { return w.part; }))
      k.push_back(n);
    return k;
  }());
  return t;
}

std::string where(const std::string&, const toml::node& n) { return "f.toml:" + std::to_string(n.source().begin.line); }

std::string error_of(const std::string& text) {
  Whole w;
  try {
    table().apply(toml::parse(text), w, where);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Keys, ReadsSectionsAndWritesTheSameBack) {
  Whole w;
  table().apply(toml::parse("count = 7\n[part]\nspeed = 2\nsize = [3, 4]\n"), w, where);
  EXPECT_EQ(w.count, 7);
  EXPECT_EQ(w.part.speed, 2.0);
  EXPECT_EQ(w.part.size, (std::array<int, 2>{3, 4}));
  const std::string text = table().toml(w, false);
  EXPECT_EQ(text, "count = 7\nname = \"x\"\n\n[part]\nspeed = 2.0\nsize = [3, 4]\n");
  Whole back;
  table().apply(toml::parse(text), back, where);
  EXPECT_EQ(table().toml(back, false), text);
}

TEST(Keys, ErrorsNameTheLineTheKeyAndWhatWasExpected) {
  EXPECT_EQ(error_of("count = 0"), "f.toml:1: count: expected an integer from 1 to 10, got 0");
  EXPECT_EQ(error_of("\n[part]\nspeed = -1"), "f.toml:3: part.speed: expected a number > 0, got -1");
  EXPECT_EQ(error_of("[part]\nsize = [1, 2.5]"),
            "f.toml:2: part.size: expected an array of 2 integers, each in [1, 9], got [1, 2.5]");
  EXPECT_EQ(error_of("cont = 1"), "f.toml:1: unknown key 'cont' (the top-level keys are count, name, [part])");
  EXPECT_EQ(error_of("[part]\nsped = 1"), "f.toml:2: unknown key 'part.sped' (the keys of [part] are speed, size)");
  EXPECT_EQ(error_of("part = 1"), "f.toml:1: part: expected a table ([part]), got the integer 1");
}

TEST(Keys, CheckReadsEveryValueOfAConfigBuiltInCodeBackThroughItsKey) {
  Whole w;
  EXPECT_NO_THROW(table().check(w, "code"));
  w.part.speed = std::numeric_limits<double>::quiet_NaN();
  try {
    table().check(w, "code", "whole.");
    FAIL() << "NaN accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "code: whole.part.speed: expected a number > 0, got nan");
  }
}

}  // namespace
}  // namespace evovox
