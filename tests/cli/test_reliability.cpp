// docs/reliability.md as the user meets it (issue 18): outputs that never clobber a device, FIFO or
// link and are checked before the work, inputs refused up front with the key and value, limits on
// work that cannot finish, the report of an unfinished run, and one table of exit codes.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "base/error.h"
#include "report/trajectory_file.h"
#include "support/run_command.h"
#include "support/text.h"

namespace evovox::test {
namespace {

namespace fs = std::filesystem;

bool is_fifo(const std::string& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0 && S_ISFIFO(info.st_mode);
}

const std::string kScene = source_file("tests/data/vxa/ascii.vxa");
const std::string kRobot = source_file("tests/data/task/pusher.json");

// The robot file with one text replaced (the first occurrence of `from`).
std::string robot_with(const std::string& from, const std::string& to) {
  std::string text = read_text(kRobot);
  text.replace(text.find(from), from.size(), to);
  return text;
}

// The names in a folder, sorted.
std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// ---- outputs (docs/reliability.md, "Outputs") ---------------------------------------------------

TEST(ReliableOutputs, AFifoIsWrittenThroughAndStaysAFifo) {
  ScratchDir dir("rel-fifo");
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);  // the reader is there first
  ASSERT_GE(reader, 0);
  const CommandResult r = run_evovox("develop --seed 1 -o " + fifo);  // a robot file fits the pipe's buffer
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::string got(1 << 16, '\0');
  const ssize_t n = ::read(reader, got.data(), got.size());
  ::close(reader);
  got.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  EXPECT_TRUE(is_fifo(fifo));
  EXPECT_TRUE(contains(got, "\"format\": \"evovox-robot\"")) << got;
}

TEST(ReliableOutputs, AFifoNoOneReadsIsRefusedAfterAWait) {
  ScratchDir dir("rel-fifo2");
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const CommandResult r = run_command("timeout 20 " + std::string(EVOVOX_BINARY) + " develop --seed 1 -o " + fifo);
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(contains(r.output, fifo + ": is a FIFO that no process reads")) << r.output;
  EXPECT_TRUE(is_fifo(fifo));
}

TEST(ReliableOutputs, StdoutIntoAPipeIsWrittenThrough) {
  // /dev/stdout -> /proc/self/fd/1 -> "pipe:[N]", a link only the kernel can follow.
  const CommandResult r = run_command(std::string(EVOVOX_BINARY) + " simulate " + kScene +
                                      " --duration 0.01 --record /dev/stdout | head -1");
  EXPECT_TRUE(contains(r.output, "t,body,com_x,com_y,com_z")) << r.output;
}

TEST(ReliableOutputs, ASymlinkIsFollowedAndKept) {
  ScratchDir dir("rel-link");
  fs::create_directories(dir.path / "real");
  write_file(dir.file("real/robot.json"), "old");
  fs::create_symlink("real/robot.json", dir.path / "link.json");
  const CommandResult r = run_evovox("develop --seed 1 -o " + dir.file("link.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir.path / "link.json"));
  EXPECT_TRUE(contains(read_text(dir.file("real/robot.json")), "evovox-robot")) << "the target holds the output";
  for (const auto& e : fs::recursive_directory_iterator(dir.path))
    EXPECT_FALSE(contains(e.path().filename().string(), ".tmp")) << e.path();
}

TEST(ReliableOutputs, EveryOutputPathIsCheckedBeforeTheSimulation) {
  ScratchDir dir("rel-paths");
  // A scene of 100 simulated seconds: refused in milliseconds, or the test would run for minutes.
  const std::string slow = "simulate " + kScene + " --duration 100";
  for (const std::string& bad : {dir.path.string(), std::string(".")}) {
    const CommandResult r = run_evovox(slow + " --record " + bad);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_TRUE(contains(r.output, bad + ": is a directory")) << r.output;
    EXPECT_FALSE(contains(r.output, "steps")) << r.output;
  }
  const CommandResult voxels = run_evovox(slow + " --record-voxels /nonexistent/v.csv");
  EXPECT_EQ(voxels.exit_code, 3) << voxels.output;
  EXPECT_TRUE(contains(voxels.output, "/nonexistent/v.csv: the folder /nonexistent does not exist")) << voxels.output;
  const CommandResult video =
      run_evovox("evaluate " + kRobot + " --env ground --duration 100 --video /nonexistent/v.mp4");
  EXPECT_EQ(video.exit_code, 3) << video.output;
  EXPECT_FALSE(contains(video.output, "fitness")) << video.output;
  const CommandResult record =
      run_evovox("evaluate " + kRobot + " --env ground --duration 100 --record " + dir.file(""));
  EXPECT_EQ(record.exit_code, 3) << record.output;
  const CommandResult develop = run_evovox("develop --seed 1 --vxa /nonexistent/r.vxa");
  EXPECT_EQ(develop.exit_code, 3) << develop.output;
  EXPECT_FALSE(contains(develop.output, "voxels:")) << "refused before growing: " << develop.output;
}

// Two outputs of one command on one file overwrote each other; a link to it counts as it. Devices
// are written through and may be shared.
TEST(ReliableOutputs, TwoOutputsOnOneFileAreRefused) {
  ScratchDir dir("rel-same");
  fs::create_symlink(dir.file("x"), dir.path / "link");
  const std::string x = dir.file("x");
  const struct {
    std::string args, later;
  } cases[] = {
      {"simulate " + kScene + " --duration 0.01 --record " + x + " --record-voxels " + x, "--record-voxels"},
      {"simulate " + kScene + " --duration 0.01 --record " + x + " --record-voxels " + dir.file("link"),
       "--record-voxels"},
      {"evaluate " + kRobot + " --env ground --duration 0.01 --record " + x + " --video " + dir.file("./x"), "--video"},
      {"develop --seed 1 -o " + x + " --vxa " + x, "--vxa"},
  };
  for (const auto& c : cases) {
    const CommandResult r = run_evovox(c.args);
    EXPECT_EQ(r.exit_code, 3) << c.args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, c.later + " names the same file as ")) << r.output;
  }
  EXPECT_EQ(names_in(dir.path), std::vector<std::string>{"link"});
  EXPECT_EQ(run_evovox("develop --seed 1 -o /dev/null --vxa /dev/null").exit_code, 0);
}

// `--duration ''` was taken as the default (or 0): every number option of every command refuses it.
TEST(ReliableInputs, AnEmptyNumberIsRefused) {
  for (const std::string& args : std::vector<std::string>{
           "evaluate " + kRobot + " --env ground --duration ''", "simulate " + kScene + " --duration ''",
           "simulate " + kScene + " --dt-frac ''", "evolve --threads '' --out /nonexistent/o", "bench --seconds ''"}) {
    const CommandResult r = run_evovox(args);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "got an empty value") || contains(r.output, "got ''")) << args << "\n" << r.output;
  }
}

TEST(ReliableOutputs, SigtermLeavesNoTemporaryFile) {
  ScratchDir dir("rel-term");
  const CommandResult r =
      run_command("timeout -s TERM 1 " + std::string(EVOVOX_BINARY) + " simulate " + source_file("bench/blob110.vxa") +
                  " --duration 1000 --record " + dir.file("c.csv") + " --record-voxels " + dir.file("v.csv"));
  EXPECT_EQ(r.exit_code, 124) << r.output;  // ended by the signal
  EXPECT_TRUE(fs::is_empty(dir.path)) << fs::directory_iterator(dir.path)->path();
}

// evaluate --video's trajectory went to $TMPDIR/evovox-video-PID.json, through a link planted there
// (exec keeps the shell's PID, $$, so the link has the name the process will use).
TEST(ReliableOutputs, AVideoWritesNothingThroughALinkPlantedInTmpdir) {
  ScratchDir dir("rel-video-link");
  fs::create_directories(dir.path / "tmp");
  write_file(dir.file("precious"), "precious");
  const CommandResult r =
      run_command("TMPDIR=" + dir.file("tmp") + " sh -c 'ln -s " + dir.file("precious") + " " + dir.file("tmp") +
                  "/evovox-video-$$.json; exec " + EVOVOX_BINARY + " evaluate " + kRobot +
                  " --env ground --duration 0.2 --video-size 32x32" + " --video " + dir.file("v.mp4") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_text(dir.file("precious")), "precious");
  EXPECT_EQ(names_in(dir.path / "tmp").size(), 1u);  // the link only: the trajectory went with its folder
  EXPECT_EQ(names_in(dir.path), (std::vector<std::string>{"precious", "tmp", "v.mp4"}));
}

// SIGTERM while ffmpeg encodes (its temporary folder, or before the fix its .v.tmp-PID.log, is
// there): neither the video's temporaries nor the trajectory in $TMPDIR stay.
TEST(ReliableOutputs, SigtermDuringAVideoLeavesNoTemporaryFile) {
  ScratchDir dir("rel-video-term");
  fs::create_directories(dir.path / "out");
  fs::create_directories(dir.path / "tmp");
  const std::string out = dir.file("out");
  const CommandResult r = run_command("TMPDIR=" + dir.file("tmp") + " " + EVOVOX_BINARY + " evaluate " + kRobot +
                                      " --env ground --duration 10 " + "--video-size 1280x720 --video " + out +
                                      "/v.mp4 > /dev/null & pid=$!; for i in $(seq 2400); do " + "ls -A " + out +
                                      " | grep -q . && break; sleep 0.05; done; kill -TERM $pid; wait $pid");
  EXPECT_EQ(r.exit_code, 128 + SIGTERM) << r.output;
  EXPECT_TRUE(names_in(dir.path / "out").empty()) << names_in(dir.path / "out")[0];
  EXPECT_TRUE(names_in(dir.path / "tmp").empty()) << names_in(dir.path / "tmp")[0];
}

// ---- inputs (docs/reliability.md, "Input") -----------------------------------------------------

TEST(ReliableInputs, DeeplyNestedJsonIsRefusedNotACrash) {
  ScratchDir dir("rel-deep");
  // Values the old messages quoted whole with dump(), which recursed once per level: SIGSEGV.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  write_file(dir.file("robot.json"), "{\"format\": " + deep + "}");
  write_file(dir.file("genome.json"), "{\"weights\": [" + deep + "]}");
  for (const std::string& args :
       {"evaluate " + dir.file("robot.json") + " --env ground", "develop --genome " + dir.file("genome.json")}) {
    const CommandResult r = run_evovox(args);
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output.substr(0, 400);
    EXPECT_TRUE(contains(r.output, "json: nested deeper than 64 levels (at byte ")) << r.output.substr(0, 400);
  }
  write_file(dir.file("traj.json"), "{\"format\": \"evovox-trajectory\", \"frames\": " + deep + "}");
  fs::create_directories(dir.path / "res/ground/run-000");
  write_file(dir.file("res/ground/run-000/generations.csv"),
             read_text(source_file("tests/data/report/experiment/ground/run-000/generations.csv")));
  const CommandResult replay =
      run_evovox("report " + dir.file("res") + " --no-replays --replay " + dir.file("traj.json"));
  EXPECT_EQ(replay.exit_code, 1) << replay.output.substr(0, 400);
  EXPECT_TRUE(contains(replay.output, dir.file("traj.json") + ": nested deeper")) << replay.output.substr(0, 400);
}

TEST(ReliableInputs, ATrajectoryWithMissingFieldsIsReadOrRefusedNeverUndefined) {
  // Found by tests/fuzz: nlohmann's const operator[] asserted on a missing key ("centre",
  // "t_start", "t") and read past an array's end.
  const std::string text = read_text(source_file("tests/data/report/trajectory.json"));
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"{\"centre\":[15.0,0.0],", "{"},
                                 {"\"centre\":[15.0,0.0]", "\"centre\":[]"},
                                 {"{\"t_start\":0.0,", "{"},
                                 {"\"t\":", "\"time\":"}}) {
    std::string changed = text;
    changed.replace(changed.find(from), from.size(), to);
    try {
      report::parse_trajectory(changed, "t.json");
    } catch (const InputError&) {
    }
  }
}

TEST(ReliableInputs, IntegersAreNotWrappedAndNumbersNameTheFile) {
  ScratchDir dir("rel-int");
  write_file(dir.file("wide.json"),
             robot_with("\"cells\": [\n    [", "\"cells\": [\n    [4294967299, 0, 0, 0],\n    ["));
  CommandResult r = run_evovox("evaluate " + dir.file("wide.json") + " --env ground");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "expected an integer of at most 32 bits, got 4294967299")) << r.output;
  write_file(dir.file("huge.json"), robot_with("\"voxel_size\": 0.01", "\"voxel_size\": 1e400"));
  r = run_evovox("evaluate " + dir.file("huge.json") + " --env ground");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, dir.file("huge.json") + ": not valid JSON")) << r.output;
  write_file(dir.file("empty.json"), robot_with("\"cells\": [", "\"cells\": [], \"old_cells\": ["));
  r = run_evovox("evaluate " + dir.file("empty.json") + " --env ground");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, dir.file("empty.json") + ": it has no voxels")) << r.output;
}

TEST(ReliableInputs, CommandLineNumbersAreFiniteAndQuotedAsGiven) {
  const CommandResult seed = run_evovox("develop --seed -1");
  EXPECT_EQ(seed.exit_code, 1) << seed.output;
  EXPECT_TRUE(contains(seed.output, "--seed: expected a whole number from 0 to 18446744073709551615, got '-1'"))
      << seed.output;
  for (const std::string option : {"--duration", "--dt-frac"}) {
    const CommandResult r = run_evovox("simulate " + kScene + " " + option + " nan");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(contains(r.output, option + ": expected a finite number")) << r.output;
  }
  const CommandResult range = run_evovox("evolve --mpi-timeout -1");
  EXPECT_EQ(range.exit_code, 1) << range.output;
  EXPECT_TRUE(contains(range.output, "--mpi-timeout: expected a finite number > 0, got '-1'")) << range.output;
  EXPECT_FALSE(contains(range.output, "179769313486")) << "DBL_MAX's 309 digits: " << range.output;
}

TEST(ReliableInputs, AWeightJustOutsideTheRangeIsPrintedExactly) {
  ScratchDir dir("rel-weight");
  std::string genome = read_text(source_file("tests/data/develop/genome_plus_x.json"));
  genome.replace(genome.find("1.0"), 3, "1.0000001");
  write_file(dir.file("g.json"), genome);
  const CommandResult r = run_evovox("develop --genome " + dir.file("g.json"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "is 1.0000001, expected a number in [-1, 1]")) << r.output;
}

TEST(ReliableInputs, ABoxInTheDesignSpaceIsRefusedWhenTheConfigIsRead) {
  ScratchDir dir("rel-box");
  const std::string set = "--set 'task.boxes=[{centre=[6,0]}]'";
  const CommandResult evolve =
      run_evovox("evolve --config " + source_file("configs/quick.toml") + " " + set + " --out " + dir.file("out"));
  EXPECT_EQ(evolve.exit_code, 1) << evolve.output;
  EXPECT_TRUE(contains(evolve.output, "--set task.boxes=[{centre=[6,0]}]: task.boxes[0].centre = [6, 0]: the box"))
      << evolve.output;
  EXPECT_TRUE(contains(evolve.output, "develop.design_size = ")) << evolve.output;
  EXPECT_FALSE(fs::exists(dir.path / "out"));
  write_file(dir.file("near.toml"), "[[boxes]]\ncentre = [0, 3]\n");
  const CommandResult evaluate = run_evovox("evaluate " + kRobot + " --env ground --scenario " + dir.file("near.toml"));
  EXPECT_EQ(evaluate.exit_code, 1) << evaluate.output;
  EXPECT_TRUE(contains(evaluate.output, dir.file("near.toml") + ": boxes[0].centre = [0, 3]: the box"))
      << evaluate.output;
  EXPECT_TRUE(contains(evaluate.output, "the design space [11, 11, 11] of " + kRobot)) << evaluate.output;
}

TEST(ReliableInputs, SetErrorsNameTheSetNotTheConfigFile) {
  const CommandResult r = run_evovox("evolve --config " + source_file("configs/quick.toml") +
                                     " --set develop.design_size=4 --print-config");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "error: --set develop.design_size=4: develop.design_size: expected an odd"))
      << r.output;
}

// ---- limits (docs/reliability.md, "Limits") ----------------------------------------------------

TEST(WorkLimits, WorkThatCannotFinishIsRefusedWithTheEstimate) {
  const CommandResult dt =
      run_command("timeout 60 " + std::string(EVOVOX_BINARY) + " simulate " + kScene + " --dt-frac 1e-300");
  EXPECT_EQ(dt.exit_code, 1) << dt.output;
  EXPECT_TRUE(contains(dt.output, kScene + ": would take ")) << dt.output;
  EXPECT_TRUE(contains(dt.output, "beyond the limit of 1e+09 steps (--max-steps)")) << dt.output;
  const CommandResult memory = run_evovox("simulate " + kScene + " --max-memory 1e-9");
  EXPECT_EQ(memory.exit_code, 1) << memory.output;
  EXPECT_TRUE(contains(memory.output, "GiB (--max-memory)")) << memory.output;
  const CommandResult evaluate = run_evovox("evaluate " + kRobot + " --env ground --max-steps 100");
  EXPECT_EQ(evaluate.exit_code, 1) << evaluate.output;
  EXPECT_TRUE(contains(evaluate.output, kRobot + ": would take ")) << evaluate.output;
  const CommandResult evolve = run_evovox("evolve --config " + source_file("configs/quick.toml") +
                                          " --set materials.bone.density=1e-12 --out /nonexistent/never");
  EXPECT_EQ(evolve.exit_code, 1) << evolve.output;
  EXPECT_TRUE(contains(evolve.output, "evolve: one evaluation (a robot filling the design space): would take"))
      << evolve.output;
}

TEST(WorkLimits, TheDefaultsRefuseNoPaperEvaluation) {
  // The paper's experiment passes the limits (and stops at its output, a folder under a file):
  // the bound of one evaluation is 7.4e5 steps (the paper's ~7e5), refused only below that.
  ScratchDir dir("rel-paper");
  write_file(dir.file("file"), "");
  const std::string paper =
      "evolve --config " + source_file("configs/paper-both.toml") + " --out " + dir.file("file/x");
  const CommandResult passes = run_evovox(paper);
  EXPECT_EQ(passes.exit_code, 3) << passes.output;
  const CommandResult refused = run_evovox(paper + " --max-steps 1e5");
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  EXPECT_TRUE(contains(refused.output, "would take 7.36e+05 steps (dt 1.36e-05 s for 10 simulated s)"))
      << refused.output;
}

// ---- the report of an unfinished run (docs/report.md, "What is missing") -----------------------

TEST(ReportOfUnfinishedRuns, SaysWhatIsMissingAndExitsZero) {
  ScratchDir dir("rel-missing");
  const std::string csv = source_file("tests/data/report/experiment/ground/run-000/generations.csv");
  const std::string header = read_text(csv).substr(0, read_text(csv).find('\n') + 1);
  fs::create_directories(dir.path / "ground/run-000");
  write_file(dir.file("ground/run-000/generations.csv"), header);  // killed in generation 0
  const CommandResult r = run_evovox("report " + dir.path.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "missing: ground/run-000: no completed generation")) << r.output;
  EXPECT_TRUE(contains(read_text(dir.file("report/report.html")), "no completed generation"));
}

TEST(ReportOfUnfinishedRuns, NanAndRepeatedRowsAreRefused) {
  ScratchDir dir("rel-csv");
  const std::string csv = read_text(source_file("tests/data/report/experiment/ground/run-000/generations.csv"));
  fs::create_directories(dir.path / "ground/run-000");
  const std::string first_row = csv.substr(csv.find('\n') + 1, csv.find('\n', csv.find('\n') + 1) - csv.find('\n'));
  write_file(dir.file("ground/run-000/generations.csv"), csv + first_row);
  CommandResult r = run_evovox("report " + dir.path.string() + " --no-replays");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "(expected one row per generation, in order)")) << r.output;
  std::string with_nan = csv;
  const std::size_t field = with_nan.rfind(",0.") + 1;
  with_nan.replace(field, with_nan.find(',', field) - field, "nan");
  write_file(dir.file("ground/run-000/generations.csv"), with_nan);
  r = run_evovox("report " + dir.path.string() + " --no-replays");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "expected a finite number or nothing, got 'nan'")) << r.output;
}

TEST(ReportOfUnfinishedRuns, AFileNamedReportIsNotReplacedAndStaleFoldersGo) {
  ScratchDir dir("rel-report");
  fs::copy(source_file("tests/data/report/experiment"), dir.path, fs::copy_options::recursive);
  fs::create_directories(dir.path / ".report.tmp-999999999");
  write_file(dir.file("report"), "my notes");
  const CommandResult r = run_evovox("report " + dir.path.string() + " --no-replays");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_EQ(read_text(dir.file("report")), "my notes");
  fs::remove(dir.path / "report");
  const CommandResult ok = run_evovox("report " + dir.path.string() + " --no-replays");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_FALSE(fs::exists(dir.path / ".report.tmp-999999999")) << "a killed report's folder, its process gone";
}

// ---- exit codes (README.md, "Exit codes") ------------------------------------------------------

TEST(ExitCodes, OneTableForEveryCommand) {
  EXPECT_EQ(run_evovox("--help").exit_code, 0);
  EXPECT_EQ(run_evovox("simulate --no-such-option").exit_code, 1);  // CLI11's own code was 109
  EXPECT_EQ(run_evovox("evaluate /nonexistent.json --env ground").exit_code, 1);
  EXPECT_EQ(run_evovox("develop --seed 1 -o /nonexistent/r.json").exit_code, 3);
  ScratchDir dir("rel-exit");
  write_file(dir.file("fast.toml"), "[physics]\nmax_speed = 1e-9\n");  // diverges at the first step
  const CommandResult diverged =
      run_evovox("evaluate " + kRobot + " --env ground --duration 0.01 --scenario " + dir.file("fast.toml"));
  EXPECT_EQ(diverged.exit_code, 2) << diverged.output;  // as simulate: the result is printed, then 2
  EXPECT_TRUE(contains(diverged.output, "diverged")) << diverged.output;
}

}  // namespace
}  // namespace evovox::test
