// The robot file: round trip, the body hash, and the errors of bad files.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "base/text.h"
#include "develop/body.h"
#include "develop/grow.h"
#include "develop/material_keys.h"
#include "develop/materials.h"
#include "base/error.h"
#include "io/genome_json.h"
#include "io/robot_json.h"
#include "support/temp_dir.h"

namespace evovox::develop {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
using test::TempDir;

const std::string kData = std::string(EVOVOX_TEST_DATA) + "/develop/";

json robot_json(const develop::Robot& robot) { return json::parse(io::robot_to_json(robot).dump()); }

// The error message of reading `j`, or "" if it reads.
std::string error_of(const json& j) {
  try {
    io::robot_from_json(j, "robot.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotJson, RoundTripOfAGrownRobot) {
  const Genome genome = random_genome(5);
  const Body body = grow(genome).body;
  const develop::Robot robot = make_robot(body, &genome);
  const TempDir dir;
  const std::string path = dir.file("robot.json");
  io::write_robot(robot, path);
  const develop::Robot back = io::read_robot(path);
  EXPECT_EQ(back, robot);  // doubles (genome, properties) round-trip exactly
  EXPECT_EQ(body_of(back), body);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  // Writing the robot read back gives the same bytes.
  const std::string again = dir.file("robot2.json");
  io::write_robot(back, again);
  std::ifstream a(path), b(again);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
}

TEST(RobotJson, FileHoldsTheSummaries) {
  const develop::Robot robot =
      make_robot(Body{11, {{5, 5, 5, kHardMuscle}, {6, 5, 5, kBone}, {5, 5, 6, kBone}}}, nullptr);
  const json j = robot_json(robot);
  EXPECT_EQ(j["format"], "evovox-robot");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["voxel_size"], 0.01);
  EXPECT_EQ(j["design_space"], json({11, 11, 11}));
  EXPECT_EQ(j["voxel_count"], 3);
  EXPECT_EQ(j["counts"]["hard muscle"], 1);
  EXPECT_EQ(j["counts"]["soft muscle"], 0);
  EXPECT_EQ(j["counts"]["bone"], 2);
  EXPECT_EQ(j["counts"]["fat"], 0);
  EXPECT_EQ(j["cells"], json({{5, 5, 5, 0}, {6, 5, 5, 2}, {5, 5, 6, 2}}));
  EXPECT_EQ(j["body_hash"], hex64(develop::body_hash(robot.cells)));
  EXPECT_FALSE(j.contains("genome"));
  ASSERT_EQ(j["palette"].size(), 4u);
  EXPECT_EQ(j["palette"][0]["name"], "hard muscle");
  EXPECT_EQ(j["palette"][0]["youngs_modulus"], 1e7);
  EXPECT_EQ(j["palette"][3]["name"], "fat");
  EXPECT_EQ(j["palette"][3]["density"], 900.0);
  EXPECT_EQ(j["palette"][3]["actuated"], false);
}

// The robot file lists a palette entry's fields by hand: this ties them to the material table, so a
// field added there (develop/material_keys.cpp) fails here until the file writes and reads it.
TEST(RobotJson, APaletteEntryHasExactlyTheFieldsOfTheMaterialTable) {
  const json entry = robot_json(make_robot(Body{}, nullptr))["palette"][0];
  std::set<std::string> written, table;
  for (const auto& [name, value] : entry.items()) written.insert(name);
  for (const Key<RobotMaterial>& k : robot_material_keys().keys()) table.insert(k.name);
  EXPECT_EQ(written, table);
}

TEST(RobotJson, PaperPalette) {
  const std::vector<develop::RobotMaterial> p = paper_palette();
  ASSERT_EQ(p.size(), 4u);
  const double modulus[] = {1e7, 1e6, 1e7, 1e6}, density[] = {1100, 1100, 2000, 900};
  const std::array<float, 4> colour[] = {{1, 0, 0, 1}, {1, 0.5f, 0, 1}, {0, 0, 1, 1}, {0, 1, 1, 1}};
  for (int m = 0; m < 4; ++m) {
    EXPECT_EQ(p[m].youngs_modulus, modulus[m]);
    EXPECT_EQ(p[m].density, density[m]);
    EXPECT_EQ(p[m].rgba, colour[m]);
    EXPECT_EQ(p[m].cte, 0.02);
    EXPECT_EQ(p[m].mu_static, 0.6);
    EXPECT_EQ(p[m].mu_kinetic, 0.5);
    EXPECT_EQ(p[m].poisson_ratio, 0.0);
    EXPECT_EQ(p[m].actuated, m < 2);
    EXPECT_EQ(p[m].amplitude, m < 2 ? 7.0 : 0.0);
    EXPECT_EQ(p[m].period, m < 2 ? 0.02 : 0.0);
  }
}

TEST(RobotJson, HandWrittenFileIsSortedAndDerivedFieldsIgnored) {
  const develop::Robot robot = io::read_robot(kData + "robot_hand.json");
  EXPECT_EQ(robot.cells, (std::vector<develop::RobotCell>{{5, 5, 4, 1}, {5, 5, 5, 0}, {6, 5, 5, 1}}));
  ASSERT_EQ(robot.palette.size(), 2u);
  EXPECT_EQ(robot.palette[1].rgba, (std::array<float, 4>{0.5f, 0.5f, 0.5f, 1.0f}));  // default
  EXPECT_TRUE(robot.genome.empty());
  EXPECT_EQ(develop::material_counts(robot), (std::vector<int>{1, 2}));
}

TEST(RobotJson, BodyHashIsStableAndOfCellsOnly) {
  // Constants from the definition (docs/develop.md), computed independently of this code.
  EXPECT_EQ(hex64(develop::body_hash(std::vector<develop::RobotCell>{})), "f52a15e9a9b5e89b");
  EXPECT_EQ(hex64(develop::body_hash(std::vector<develop::RobotCell>{{5, 5, 5, 0}})), "1ec9bf9ddb0c3b80");
  EXPECT_EQ(hex64(develop::body_hash(std::vector<develop::RobotCell>{{5, 5, 5, 0}, {6, 5, 5, 2}})), "474b89071dca4ca0");
  const Body body{11, {{5, 5, 5, kHardMuscle}, {6, 5, 5, kBone}}};
  EXPECT_NE(body_hash(body), body_hash(Body{11, {{5, 5, 5, kHardMuscle}, {6, 5, 5, kFat}}}));
  EXPECT_NE(body_hash(body), body_hash(Body{11, {{5, 5, 5, kHardMuscle}, {5, 6, 5, kBone}}}));
  // The genome and the palette do not enter the hash.
  develop::Robot a = make_robot(body, nullptr);
  const Genome genome = random_genome(1);
  develop::Robot b = make_robot(body, &genome);
  b.palette[0].youngs_modulus = 3e6;
  EXPECT_EQ(develop::body_hash(a.cells), develop::body_hash(b.cells));
}

TEST(RobotJson, ErrorsNameTheKeyAndWhatWasExpected) {
  const json good = robot_json(make_robot(Body{11, {{5, 5, 5, kHardMuscle}}}, nullptr));
  ASSERT_EQ(error_of(good), "");
  const auto with = [&](const std::function<void(json&)>& change) {
    json j = good;
    change(j);
    return error_of(j);
  };
  const auto expect_message = [](const std::string& message, const std::string& part) {
    EXPECT_NE(message.find(part), std::string::npos) << message;
    EXPECT_EQ(message.rfind("robot.json: ", 0), 0u) << message;
  };
  expect_message(with([](json& j) { j["format"] = "other"; }), "format: expected \"evovox-robot\", got \"other\"");
  expect_message(with([](json& j) { j["version"] = 2; }), "version 1, got 2");
  expect_message(with([](json& j) { j.erase("voxel_size"); }), "voxel_size: missing");
  expect_message(with([](json& j) { j["voxel_size"] = -1; }), "positive");
  expect_message(with([](json& j) { j["design_space"] = {11, 11}; }), "design_space");
  expect_message(with([](json& j) { j["cells"].push_back({11, 5, 5, 0}); }), "cells[1]: cell [11,5,5,0] lies outside");
  expect_message(with([](json& j) { j["cells"].push_back({5, 5, 5, 1}); }), "listed twice");
  expect_message(with([](json& j) { j["cells"][0][3] = 4; }), "not a palette index");
  expect_message(with([](json& j) { j["cells"][0] = {5, 5}; }), "[x, y, z, material]");
  expect_message(with([](json& j) { j["palette"][1]["poisson_ratio"] = 0.3; }),
                 "palette[1].poisson_ratio: expected a number equal to 0, got 0.3");
  expect_message(with([](json& j) { j["palette"][2].erase("density"); }), "palette[2].density: missing");
  expect_message(with([](json& j) { j["palette"][2]["name"] = "hard muscle"; }), "earlier material");
  // A palette entry is read through the material table, with a config's messages.
  expect_message(with([](json& j) { j["palette"][0]["period"] = 0; }),
                 "palette[0].period: expected a number > 0 for an actuated material, got 0");
  expect_message(with([](json& j) { j["palette"][2]["density"] = -1; }),
                 "palette[2].density: expected a number > 0, got -1");
  expect_message(with([](json& j) { j["palette"][3]["rgba"] = {0, 0, 2, 1}; }), "palette[3].rgba: expected");
  expect_message(with([](json& j) { j["palette"][3]["actuated"] = 1; }), "palette[3].actuated: expected");
  expect_message(with([](json& j) { j["palette"][1]["cte"] = nullptr; }),
                 "palette[1].cte: expected a number, got null");
  expect_message(with([](json& j) { j["genome"] = {0.5, "x"}; }), "genome: expected numbers");
}

TEST(RobotJson, UnreadableFiles) {
  EXPECT_THROW(io::read_robot(kData + "no_such_file.json"), InputError);
  const TempDir dir;
  const std::string path = dir.file("broken.json");
  std::ofstream(path) << "{\"format\": ";
  try {
    io::read_robot(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
}

TEST(GenomeFile, ReadWriteAndErrors) {
  const Genome g = io::read_genome(kData + "genome_plus_x.json");
  EXPECT_EQ(g[hidden_weight_index(0, kInBias)], 1.0);
  EXPECT_EQ(g[output_weight_index(kOutXAdd, 0)], 1.0);
  EXPECT_EQ(grow(g).body.cells.size(), 6u);
  const TempDir dir;
  const std::string path = dir.file("genome.json");
  const Genome r = random_genome(9);
  io::write_genome(r, path);
  EXPECT_EQ(io::read_genome(path), r);
  const auto message = [](const std::string& file) -> std::string {
    try {
      io::read_genome(kData + file);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message("genome_short.json").find("has 244 values, expected 245"), std::string::npos);
  EXPECT_NE(message("genome_out_of_range.json").find("\"weights\"[17] is 1.5"), std::string::npos)
      << message("genome_out_of_range.json");
  EXPECT_NE(message("robot_hand.json").find("{\"weights\""), std::string::npos);
}

}  // namespace
}  // namespace evovox::develop
