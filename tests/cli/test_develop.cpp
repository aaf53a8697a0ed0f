// `evovox develop` as a user runs it.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>

#include "base/text.h"
#include "develop/body.h"
#include "io/genome_json.h"
#include "io/robot_json.h"
#include "io/vxa_read.h"
#include "support/temp_dir.h"

#include "support/run_command.h"
#include "support/text.h"

namespace evovox::develop {
namespace {

using evovox::test::CommandResult;
CommandResult run(const std::string& args) { return evovox::test::run_evovox(args); }

using test::contains;

const std::string kData = std::string(EVOVOX_TEST_DATA) + "/develop/";

TEST(DevelopCommand, Seed1PrintsAValidBodyAndWritesIt) {
  const test::TempDir dir;
  const std::string json = dir.file("robot.json"), vxa = dir.file("robot.vxa");
  const CommandResult r = run("develop --seed 1 -o " + json + " --vxa " + vxa);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "valid: yes")) << r.output;
  EXPECT_TRUE(contains(r.output, "hard muscle")) << r.output;
  EXPECT_TRUE(contains(r.output, "growth stopped changing after step")) << r.output;
  const develop::Robot robot = io::read_robot(json);
  EXPECT_EQ(check_validity(body_of(robot)), Validity::Valid);
  EXPECT_EQ(robot.genome.size(), 245u);
  EXPECT_TRUE(contains(r.output, "voxels: " + std::to_string(robot.cells.size()) + " ("));
  EXPECT_TRUE(contains(r.output, hex64(develop::body_hash(robot.cells))));
  EXPECT_EQ(io::read_vxa(vxa).voxels.size(), robot.cells.size());
}

TEST(DevelopCommand, GenomeFileAndTrace) {
  const CommandResult r = run("develop --genome " + kData + "genome_plus_x.json --trace");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "step   1: 2 voxels")) << r.output;
  EXPECT_TRUE(contains(r.output, "step 100: 6 voxels")) << r.output;
  EXPECT_TRUE(contains(r.output, "voxels: 6 (hard muscle 6, soft muscle 0, bone 0, fat 0)")) << r.output;
  EXPECT_TRUE(contains(r.output, "growth stopped changing after step 5 of 100")) << r.output;
}

TEST(DevelopCommand, InvalidFirstGenomeIsReplacedUnlessAskedNotTo) {
  CommandResult r = run("develop --seed 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "genome 2 of the seed's stream")) << r.output;
  EXPECT_TRUE(contains(r.output, "valid: yes")) << r.output;
  r = run("develop --seed 2 --first");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "valid: no (no muscle voxel)")) << r.output;
}

TEST(DevelopCommand, Errors) {
  CommandResult r = run("develop");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "--genome FILE.json or --seed N")) << r.output;
  r = run("develop --genome " + kData + "genome_short.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "genome_short.json: \"weights\" has 244 values, expected 245")) << r.output;
  r = run("develop --genome " + kData + "missing.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.output, "missing.json: cannot read the")) << r.output;
  r = run("develop --genome " + kData + "genome_plus_x.json --seed 3");
  EXPECT_NE(r.exit_code, 0);
}

TEST(DevelopCommand, CppnSeedWritesARobotWhoseGenomeFileRepaintsIt) {
  const test::TempDir dir;
  const CommandResult r = run("develop --encoding cppn --seed 1 -o " + dir.file("cppn.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "cppn genome")) << r.output;
  EXPECT_TRUE(contains(r.output, "valid: yes")) << r.output;
  const develop::Robot robot = io::read_robot(dir.file("cppn.json"));
  ASSERT_EQ(robot.genome.size(), 157u);
  EXPECT_TRUE(contains(r.output, hex64(develop::body_hash(robot.cells))));
  // The genome file names its encoding: `develop --genome` paints it without --encoding.
  io::write_genome_file({Encoding::Cppn, robot.genome}, dir.file("genome.json"));
  const CommandResult again = run("develop --genome " + dir.file("genome.json") + " -o " + dir.file("again.json"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(io::read_robot(dir.file("again.json")), robot);
  // A developmental genome under develop.encoding = cppn, and --trace with a CPPN, are refused.
  const CommandResult mixed = run("develop --encoding cppn --genome " + kData + "genome_plus_x.json");
  EXPECT_EQ(mixed.exit_code, 1);
  EXPECT_TRUE(contains(mixed.output, "genome_plus_x.json: a \"developmental\" genome, but develop.encoding = cppn"))
      << mixed.output;
  const CommandResult trace = run("develop --encoding cppn --seed 1 --trace");
  EXPECT_EQ(trace.exit_code, 1);
  EXPECT_TRUE(contains(trace.output, "--trace: only with develop.encoding = developmental")) << trace.output;
}

TEST(DevelopCommand, Stats) {
  const CommandResult r = run("develop --stats 20 --seed 5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "Random genomes: 20 (the first genome of seeds 5..24)")) << r.output;
  EXPECT_TRUE(contains(r.output, "Invalid bodies:")) << r.output;
}

}  // namespace
}  // namespace evovox::develop
