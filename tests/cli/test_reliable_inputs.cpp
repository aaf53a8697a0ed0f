// docs/reliability.md, "Input" and "Limits", as the user meets them (issue 33): every reader
// refuses input nested past one limit instead of overflowing the stack, and an input that is a
// FIFO no process writes is an error after a bounded wait, not a hang.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "support/run_command.h"
#include "support/text.h"

namespace evovox::test::reliable_inputs {
namespace {

const std::string kScene = source_file("tests/data/vxa/ascii.vxa");
const std::string kRobot = source_file("tests/data/task/pusher.json");
namespace fs = std::filesystem;

constexpr int kDeep = 100000;  // 50,000 levels were read; 100,000 ended in SIGSEGV

std::string repeated(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * n);
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

std::string dotted_key(int parts) { return repeated("a.", parts - 1) + "a"; }

void expect_nesting_refused(const std::string& args, const std::string& source) {
  const CommandResult r = run_evovox(args);
  EXPECT_EQ(r.exit_code, 1) << args.substr(0, 200) << "\n" << r.output.substr(0, 400);
  EXPECT_TRUE(contains(r.output, source + ": nested deeper than 64 levels (at ")) << r.output.substr(0, 400);
}

TEST(ReliableInputs, DeeplyNestedXmlAndTomlAreRefusedNotACrash) {
  ScratchDir dir("in-deep");
  write_file(dir.file("d.vxd"), "<VXD>" + repeated("<a>", kDeep) + repeated("</a>", kDeep) + "</VXD>");
  expect_nesting_refused("simulate " + kScene + " --vxd " + dir.file("d.vxd"), dir.file("d.vxd"));
  std::string scene = read_text(kScene);
  scene.insert(scene.find("</VXA>"), repeated("<b>", kDeep) + repeated("</b>", kDeep));
  write_file(dir.file("s.vxa"), scene);
  expect_nesting_refused("simulate " + dir.file("s.vxa"), dir.file("s.vxa"));
  write_file(dir.file("config.toml"), dotted_key(kDeep) + " = 1\n");
  expect_nesting_refused("evaluate " + kRobot + " --env ground --config " + dir.file("config.toml"),
                         dir.file("config.toml"));
  write_file(dir.file("header.toml"), "[" + dotted_key(kDeep) + "]\n");
  expect_nesting_refused("develop --config " + dir.file("header.toml"), dir.file("header.toml"));
  write_file(dir.file("scenario.toml"), dotted_key(kDeep) + " = 1\n");
  expect_nesting_refused("evaluate " + kRobot + " --env ground --scenario " + dir.file("scenario.toml"),
                         dir.file("scenario.toml"));
  // One argument is at most 128 KiB (MAX_ARG_STRLEN): 60,000 parts.
  write_file(dir.file("set.txt"), "task.duration={" + dotted_key(60000) + "=1}");
  expect_nesting_refused("evaluate " + kRobot + " --env ground --set \"$(cat " + dir.file("set.txt") + ")\"",
                         "--set task.duration");
}

TEST(ReliableInputs, NestingUpToTheLimitIsRead) {
  ScratchDir dir("in-limit");
  // 63 elements under <VXA> (64 levels) are ignored with a warning, not refused.
  std::string scene = read_text(kScene);
  scene.insert(scene.find("</VXA>"), repeated("<b>", 63) + repeated("</b>", 63));
  write_file(dir.file("s.vxa"), scene);
  const CommandResult r = run_evovox("simulate " + dir.file("s.vxa") + " --duration 0.001");
  EXPECT_EQ(r.exit_code, 0) << r.output.substr(0, 400);
  // A key of 64 parts is the root table and 63 tables, 64 levels: read (and refused as an unknown key).
  write_file(dir.file("config.toml"), dotted_key(64) + " = 1\n");
  const CommandResult c = run_evovox("develop --config " + dir.file("config.toml"));
  EXPECT_EQ(c.exit_code, 1) << c.output.substr(0, 400);
  EXPECT_FALSE(contains(c.output, "nested deeper")) << c.output.substr(0, 400);
}

// Runs every command line at once (each waits its 5 s at the same time) and returns their results.
std::vector<CommandResult> run_together(const std::vector<std::string>& args, const ScratchDir& dir) {
  std::string script;
  for (std::size_t i = 0; i < args.size(); ++i)
    script += "(" + std::string(EVOVOX_BINARY) + " " + args[i] + " >" + dir.file("out" + std::to_string(i)) +
              " 2>&1; echo $? >" + dir.file("rc" + std::to_string(i)) + ") & ";
  run_command(script + "wait");
  std::vector<CommandResult> results;
  for (std::size_t i = 0; i < args.size(); ++i)
    results.push_back(
        {std::stoi(read_text(dir.file("rc" + std::to_string(i)))), read_text(dir.file("out" + std::to_string(i)))});
  return results;
}

TEST(ReliableInputs, AFifoNoOneWritesIsRefusedAfterAWaitAsEveryInput) {
  ScratchDir dir("in-fifo");
  const std::string fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(dir.path / "res/ground/run-000");
  ASSERT_EQ(::mkfifo(dir.file("res/ground/run-000/generations.csv").c_str(), 0600), 0);
  const std::vector<std::string> args = {
      "develop --genome " + fifo,                                 // genome
      "develop --seed 1 --config " + fifo,                        // config
      "evaluate " + kRobot + " --env ground --scenario " + fifo,  // scenario
      "simulate " + fifo,                                         // scene
      "simulate " + kScene + " --vxd " + fifo,                    // VXD
      "evaluate " + fifo + " --env ground",                       // robot
      "report " + dir.file("res") + " --no-replays",              // a report's CSV
  };
  const std::vector<CommandResult> results = run_together(args, dir);
  for (std::size_t i = 0; i < args.size(); ++i) {
    EXPECT_EQ(results[i].exit_code, 1) << args[i] << "\n" << results[i].output;
    EXPECT_TRUE(contains(results[i].output, ": no data came in 5 s")) << args[i] << "\n" << results[i].output;
  }
}

TEST(ReliableInputs, AFifoThatIsWrittenIsRead) {
  ScratchDir dir("in-fifo-read");
  const std::string fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const CommandResult r = run_command("cat " + source_file("tests/data/develop/genome_plus_x.json") + " >" + fifo +
                                      " & " + std::string(EVOVOX_BINARY) + " develop --genome " + fifo);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "voxels")) << r.output;
}

// ---- work limits (docs/reliability.md, "Limits") ------------------------------------------------

void expect_refused(const std::string& args, const std::string& part) {
  const CommandResult r = run_evovox(args);
  EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output.substr(0, 600);
  EXPECT_TRUE(contains(r.output, part)) << args << "\n" << r.output.substr(0, 600);
}

TEST(WorkLimits, DegenerateNumbersArePastTheLimitNotZeroWork) {
  ScratchDir dir("in-limits");
  const std::string steps = "simulated s), beyond the limit of 1e+09 steps (--max-steps)";
  // A step that underflows to 0 was an estimate of 0 steps, and a loop without end.
  expect_refused("simulate " + kScene + " --dt-frac 1e-320", "would take inf steps (dt 0 s");
  const std::string quick = "evolve --config " + source_file("configs/quick.toml") + " --out " + dir.file("out");
  expect_refused(quick + " --set materials.fat.density=1e-300", steps);
  expect_refused(quick + " --set materials.bone.youngs_modulus=1.7e308", steps);
  EXPECT_FALSE(fs::exists(dir.path / "out"));
  expect_refused("simulate " + kScene + " --record " + dir.file("r.csv") + " --record-every 1e-300",
                 "--record-every: would record 7.5e+299 samples");
  expect_refused("evaluate " + kRobot + " --env ground --record " + dir.file("t.json") + " --frame-rate 1e300",
                 "--frame-rate: would record 1e+301 samples");
  expect_refused("bench --seconds 1e300", "bench: blob110: would take");
  fs::copy(source_file("tests/data/report/experiment"), dir.path / "res", fs::copy_options::recursive);
  expect_refused("report " + dir.file("res") + " --multi-target-duration 1e300", steps);
  EXPECT_FALSE(fs::exists(dir.path / "t.json")) << "refused before any output";
}

// ---- statuses and messages (docs/reliability.md, "Exit codes") ----------------------------------

TEST(ExitCodes, APathTooLongIsAnOutputErrorAndALongValidNameWorks) {
  ScratchDir dir("in-names");
  const CommandResult r =
      run_evovox("evolve --config " + source_file("configs/quick.toml") + " --out " + dir.file(std::string(300, 'a')));
  EXPECT_EQ(r.exit_code, 3) << r.output.substr(0, 400);
  EXPECT_TRUE(contains(r.output, "File name too long")) << r.output.substr(0, 400);
  // 250 bytes is a valid name; its temporary PATH.tmp-PID-N would pass 255.
  for (const std::string ext : {".json", ".vxa"}) {
    const std::string name = dir.file(std::string(250 - ext.size(), 'b') + ext);
    const CommandResult w = run_evovox("develop --seed 1 " + std::string(ext == ".json" ? "-o " : "--vxa ") + name);
    EXPECT_EQ(w.exit_code, 0) << w.output.substr(0, 400);
    EXPECT_TRUE(fs::is_regular_file(name)) << name;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 2) << "no temporary left";
}

TEST(ExitCodes, AFailedWriteNamesItsReasonNotInputOutputError) {
  ScratchDir dir("in-full");
  // A file-size limit fails the write as a full disk does, with its own errno (EFBIG); SIGXFSZ
  // ignored, so that the write returns the error. The reason used to be lost: "Input/output error".
  const CommandResult r = run_command("bash -c 'trap \"\" XFSZ; ulimit -f 1; " + std::string(EVOVOX_BINARY) +
                                      " develop --seed 1 --vxa " + dir.file("big.vxa") + "'");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(contains(r.output, "big.vxa: cannot write file: File too large")) << r.output;
  EXPECT_TRUE(fs::is_empty(dir.path)) << "the temporary is removed";
  const CommandResult full = run_evovox("develop --seed 1 --vxa /dev/full");
  EXPECT_EQ(full.exit_code, 3) << full.output;
  EXPECT_TRUE(contains(full.output, "/dev/full: cannot write file: No space left on device")) << full.output;
}

std::string scene_with(const std::string& from, const std::string& to) {
  std::string text = read_text(kScene);
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(ExitCodes, APhysicallyImpossibleSceneIsBadInputNotADivergence) {
  ScratchDir dir("in-physics");
  const std::pair<std::string, std::string> cases[] = {
      {"<Lattice_Dim>0.02</Lattice_Dim>", "<Lattice_Dim>1e300</Lattice_Dim>"},
      {"<GravAcc>-9.81</GravAcc>", "<GravAcc>-1e308</GravAcc>"},
      {"0.0,0.25,0.0,0.0,0.5,-0.125", "0.0,1e308,0.0,0.0,0.5,-0.125"},
      {"<Density>1100</Density>", "<Density>1e-300</Density>"},
  };
  for (const auto& [from, to] : cases) {
    write_file(dir.file("s.vxa"), scene_with(from, to));
    const CommandResult r = run_evovox("simulate " + dir.file("s.vxa"));
    EXPECT_EQ(r.exit_code, 1) << to << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "evovox: error: " + dir.file("s.vxa") + ": ")) << to << "\n" << r.output;
    EXPECT_FALSE(contains(r.output, "diverged")) << r.output;
  }
}

TEST(ExitCodes, DevelopAloneIsNotRefusedForTheTasksBox) {
  const CommandResult r = run_evovox("develop --seed 1 --set develop.design_size=31");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // With --evaluate the task is used, and its box checked.
  const CommandResult e = run_evovox("develop --seed 1 --set develop.design_size=31 --evaluate ground");
  EXPECT_EQ(e.exit_code, 1) << e.output;
  EXPECT_TRUE(contains(e.output, "overlaps the design space")) << e.output;
}

}  // namespace
}  // namespace evovox::test::reliable_inputs
