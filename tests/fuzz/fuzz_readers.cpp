// A deterministic mutation fuzzer over evovox's readers (docs/reliability.md, "Input"): the VXA
// reader and its VXD overlays, robot, genome, trajectory and checkpoint files, the experiment
// config, a --set value, the scenario file and a run's results CSV (Python's conversion of
// settings has its generated inputs in python/tests/test_inputs.py). Each reader gets mutated
// copies of the project's own files (tests/data, configs, bench): bytes flipped, inserted,
// deleted, repeated, spliced, and tokens that broke readers before (deep nesting of brackets,
// elements and dotted keys, 1e400, 4294967299, nan). Every input must parse or throw InputError; any other
// exception fails the run (exit 1, the input saved as fuzz-failure-READER-N), and a crash or a
// sanitizer report ends it. Fixed seed: the same inputs every run. Run by .ci/run under ASan+UBSan:
//   evovox_fuzz SOURCE_DIR [--iterations N] [--max-seconds S]   (per reader; defaults 20000, 30)
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "develop/genome.h"
#include "experiment/checkpoint.h"
#include "experiment/config.h"
#include "base/error.h"
#include "io/genome_json.h"
#include "io/robot_json.h"
#include "io/vxa_read.h"
#include "report/results_reader.h"
#include "report/trajectory_file.h"
#include "task/scenario_toml.h"

namespace {

namespace fs = std::filesystem;
using namespace evovox;

// splitmix64: the fuzzer's only randomness, seeded with a constant.
struct Random {
  std::uint64_t state = 0x5eed0f0e70e70f5eULL;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n ? static_cast<std::size_t>(next() % n) : 0; }
};

const std::vector<std::string> kTokens = {"[",
                                          "]",
                                          "{",
                                          "}",
                                          "\"",
                                          ",",
                                          ":",
                                          "=",
                                          "<",
                                          ">",
                                          "/",
                                          "\n",
                                          "\\",
                                          "\\u0000",
                                          "nan",
                                          "inf",
                                          "-inf",
                                          "1e400",
                                          "-1",
                                          "0",
                                          "4294967299",
                                          "9223372036854775808",
                                          "-2147483649",
                                          "1.0000001",
                                          "null",
                                          "true",
                                          "[[[[[[[[",
                                          "]]]]",
                                          "<Voxel>",
                                          "</Voxel>",
                                          "<Layer><![CDATA[",
                                          "]]></Layer>",
                                          "[task]",
                                          "[[boxes]]",
                                          "centre = [0, 0]",
                                          "base = ",
                                          "\"cells\": [[",
                                          "\"weights\": [",
                                          "0.000000000000000000001",
                                          "1e308",
                                          "\xff\xfe",
                                          "'''",
                                          "\"\"\"",
                                          "#"};

// What nests once per copy: JSON and TOML brackets, XML elements, TOML dotted keys.
const std::vector<std::string> kNesting = {"[", "{", "<a>", "a.", "x = {"};

std::string repeated(const std::string& unit, std::size_t n) {
  std::string out;
  out.reserve(unit.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += unit;
  return out;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One to four mutations of `input`, another seed available for splicing.
std::string mutate(std::string s, const std::string& other, Random& rng) {
  const int n = 1 + static_cast<int>(rng.below(4));
  for (int k = 0; k < n; ++k) {
    const std::size_t at = rng.below(s.size() + 1);
    switch (rng.below(7)) {
      case 0:
        if (!s.empty()) s[rng.below(s.size())] ^= static_cast<char>(1u << rng.below(8));
        break;
      case 1: s.insert(at, 1, static_cast<char>(rng.below(256))); break;
      case 2: s.erase(at, rng.below(64)); break;
      case 3: s.insert(at, s.substr(rng.below(s.size() + 1), rng.below(128))); break;
      case 4: s.insert(at, kTokens[rng.below(kTokens.size())]); break;
      case 5: s = s.substr(0, at) + other.substr(rng.below(other.size() + 1)); break;
      default: s.insert(at, repeated(kNesting[rng.below(kNesting.size())], rng.below(4) ? 70 : 100000)); break;
    }
    if (s.size() > (1u << 20)) s.resize(1u << 20);
  }
  return s;
}

struct Reader {
  std::string name;
  std::vector<std::string> seeds;                                              // paths under the source folder
  std::function<void(const std::string& text, const std::string& file)> read;  // file: the text, on disk
  std::vector<std::string> seed_texts = {};  // seeds made here (no such file in the tree)
};

// A checkpoint as evolve writes it, of a run of two generations.
std::string checkpoint_seed() {
  experiment::Checkpoint c;
  c.generation = 2;
  c.files["generations.csv"] = {120, 0x1234};
  c.population.emplace_back();
  c.cache.emplace_back(0x42, exec::Evaluation{});
  return experiment::checkpoint_text(c);
}

std::vector<Reader> readers(const fs::path& source) {
  return {
      {"vxa",
       {"tests/data/vxa/ascii.vxa", "tests/data/vxa/base64.vxa", "tests/data/vxa/zlib.vxa", "tests/data/vxa/fluid.vxa",
        "tests/data/vxa/voxcraft.vxa", "tests/data/vxa/legacy.vxa", "bench/blob110.vxa"},
       [](const std::string& text, const std::string&) { io::read_vxa_string(text, "fuzz.vxa"); }},
      {"robot",
       {"tests/data/develop/robot_hand.json", "tests/data/task/pusher.json"},
       [](const std::string&, const std::string& file) { io::read_robot(file); }},
      {"genome",
       {"tests/data/develop/genome_plus_x.json", "tests/data/develop/genome_short.json"},
       [](const std::string&, const std::string& file) { io::read_genome(file); }},
      {"trajectory",
       {"tests/data/report/trajectory.json"},
       [](const std::string& text, const std::string&) { report::parse_trajectory(text, "fuzz.json"); }},
      {"config",
       {"configs/quick.toml", "configs/paper-both.toml"},
       [](const std::string& text, const std::string&) { experiment::parse_experiment(text, "fuzz.toml"); }},
      {"scenario",
       {"configs/scenario-multi-target.toml"},
       [](const std::string&, const std::string& file) { task::read_scenario(file); }},
      {"vxd",
       {"tests/data/vxa/overlay_settings.vxd", "tests/data/vxa/overlay_structure.vxd",
        "tests/data/vxa/overlay_dtfrac.vxd"},
       [source](const std::string&, const std::string& file) {
         io::read_vxa((source / "tests/data/vxa/ascii.vxa").string(), {file});
       }},
      {"checkpoint",
       {},
       [](const std::string& text, const std::string&) { experiment::parse_checkpoint(text, "fuzz.json"); },
       {checkpoint_seed()}},
      {"set",
       {},
       [](const std::string& text, const std::string&) {
         experiment::parse_experiment("", "fuzz", {"task.duration=" + text});
       },
       {"1.5", "[1, 2.5]", "{a = 1}", "\"s\"", "[[1], [2, [3]]]"}},
      {"results",
       {"tests/data/report/experiment/ground/run-000/generations.csv"},
       [](const std::string&, const std::string& file) {
         report::read_run(fs::path(file).parent_path().string(), "ground", 0);
       }},
  };
}

// Runs one reader over mutated inputs; false at the first input that ends in anything but
// success or InputError.
bool fuzz(const Reader& r, const fs::path& source, long iterations, double max_seconds, const fs::path& scratch) {
  std::vector<std::string> seeds = r.seed_texts;
  for (const std::string& s : r.seeds) seeds.push_back(read_file(source / s));
  Random rng;
  // The results reader reads DIR/generations.csv of a run folder of its own.
  fs::create_directories(scratch / r.name);
  const std::string file = (scratch / r.name / (r.name == "results" ? "generations.csv" : "input")).string();
  const auto start = std::chrono::steady_clock::now();
  long done = 0, refused = 0;
  for (; done < iterations; ++done) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > max_seconds) break;
    const std::string input = mutate(seeds[rng.below(seeds.size())], seeds[rng.below(seeds.size())], rng);
    std::ofstream(file, std::ios::binary) << input;
    try {
      r.read(input, file);
    } catch (const InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      const std::string saved = "fuzz-failure-" + r.name + "-" + std::to_string(done);
      std::ofstream(saved, std::ios::binary) << input;
      std::fprintf(stderr, "fuzz %s: input %ld threw %s, not InputError (saved as %s)\n", r.name.c_str(), done,
                   e.what(), saved.c_str());
      return false;
    }
  }
  std::printf("fuzz %-10s %6ld inputs (%ld refused with InputError, %ld read)\n", r.name.c_str(), done, refused,
              done - refused);
  std::fflush(stdout);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: evovox_fuzz SOURCE_DIR [--iterations N] [--max-seconds S]\n");
    return 2;
  }
  long iterations = 20000;
  double max_seconds = 30;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--iterations") iterations = std::atol(argv[i + 1]);
    if (std::string(argv[i]) == "--max-seconds") max_seconds = std::atof(argv[i + 1]);
  }
  const fs::path scratch = fs::temp_directory_path() / ("evovox-fuzz-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  std::printf("fuzz: inputs in %s (after a crash, READER/ there holds the one that crashed it)\n", scratch.c_str());
  bool ok = true;
  for (const Reader& r : readers(argv[1])) ok = ok && fuzz(r, argv[1], iterations, max_seconds, scratch);
  fs::remove_all(scratch);
  return ok ? 0 : 1;
}
