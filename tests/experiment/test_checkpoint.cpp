// Checkpoints round-trip exactly and are refused when corrupt; results files are checked against
// the checkpoint and cut back to it.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "experiment/checkpoint.h"
#include "experiment/results_file.h"
#include "base/text.h"
#include "base/error.h"
#include "support/temp_dir.h"
#include "support/results_files.h"

namespace evovox::experiment {
namespace {

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

Checkpoint sample() {
  Checkpoint c;
  c.condition = "both";
  c.run = 3;
  c.seed = 0xfedcba9876543210ULL;
  c.config = "[evolution]\npopulation = 2\n";
  c.generation = 7;
  c.next_id = 99;
  c.last_best = {12, -1};
  evolve::Individual a;
  a.id = 12;
  a.genes = {0.1, -1.0, 0.30000000000000004, 1e-300, -0.7071067811865476};
  a.origin = evolve::Origin::Crossover;
  a.parent1 = 4;
  a.parent2 = 9;
  a.birth = 5;
  a.age = 6;
  a.birth_age = 4;
  a.evaluated = true;
  a.fitness = {1.0625, 0.1 + 0.2};
  a.key = 0xffffffffffffffffULL;
  a.traits = {10, 1, 2, 3, 4};
  a.cache_hits = 1;
  evolve::Individual b = a;
  b.id = 13;
  b.origin = evolve::Origin::Random;
  b.parent1 = b.parent2 = evolve::kNoParent;
  b.diverged = true;
  b.reason = "water: speed 130 m/s > 100, \"step\" 12";
  b.fitness = {0.5, std::nan("")};
  c.population = {a, b};
  c.cache = {{5, exec::Evaluation{{0.25}, false, "", 100}}, {6, exec::Evaluation{{}, true, "nan at step 3", 7}}};
  c.files["generations.csv"] = {120, 0x1234};
  return c;
}

TEST(Checkpoint, RoundTripsExactly) {
  const Checkpoint c = sample();
  const std::string text = checkpoint_text(c);
  const Checkpoint d = parse_checkpoint(text, "cp.json");
  EXPECT_EQ(d.condition, "both");
  EXPECT_EQ(d.run, 3);
  EXPECT_EQ(d.seed, c.seed);
  EXPECT_EQ(d.config, c.config);
  EXPECT_EQ(d.generation, 7);
  EXPECT_EQ(d.next_id, 99u);
  EXPECT_EQ(d.last_best, c.last_best);
  ASSERT_EQ(d.population.size(), 2u);
  EXPECT_EQ(d.population[0].genes, c.population[0].genes);  // bit for bit
  EXPECT_EQ(d.population[0].fitness, c.population[0].fitness);
  EXPECT_EQ(d.population[0].key, c.population[0].key);
  EXPECT_EQ(d.population[0].origin, evolve::Origin::Crossover);
  EXPECT_EQ(d.population[1].parent1, evolve::kNoParent);
  EXPECT_TRUE(std::isnan(d.population[1].fitness[1]));
  EXPECT_EQ(d.population[1].reason, c.population[1].reason);
  ASSERT_EQ(d.cache.size(), 2u);
  EXPECT_EQ(d.cache[0].second, c.cache[0].second);
  EXPECT_EQ(d.cache[1].second, c.cache[1].second);
  EXPECT_EQ(d.files.at("generations.csv"), (FileMark{120, 0x1234}));
  EXPECT_EQ(checkpoint_text(d), text);
}

std::string refusal(const std::string& text) {
  try {
    parse_checkpoint(text, "run/checkpoint.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, CorruptOrForeignFilesAreRefused) {
  const std::string text = checkpoint_text(sample());
  std::string e = refusal(text.substr(0, text.size() / 2));
  EXPECT_NE(e.find("run/checkpoint.json: corrupt checkpoint (not valid JSON"), std::string::npos) << e;

  std::string edited = text;
  edited.replace(edited.find("\"next_id\": 99"), 13, "\"next_id\": 98");
  e = refusal(edited);
  EXPECT_NE(e.find("corrupt checkpoint (checksum mismatch"), std::string::npos) << e;

  e = refusal("{\"format\": \"something-else\"}");
  EXPECT_NE(e.find("not an evovox checkpoint"), std::string::npos) << e;

  std::string newer = text;
  newer.replace(newer.find("\"version\": 1"), 12, "\"version\": 2");
  e = refusal(newer);
  EXPECT_NE(e.find("checkpoint version 2"), std::string::npos) << e;

  e = refusal("");
  EXPECT_NE(e.find("corrupt checkpoint"), std::string::npos) << e;
}

TEST(ResultsFile, ResumeChecksAndCutsBackToTheMark) {
  const test::TempDir dir;
  const std::string path = dir.file("g.csv");
  FileMark mark;
  {
    ResultsFile f;
    f.create(path, "a,b\n");
    f.append("1,2\n");
    mark = f.mark();
    f.append("3,4\n");  // written after the "checkpoint"
  }
  EXPECT_EQ(mark.bytes, 8u);
  EXPECT_EQ(mark.hash, fnv1a(std::string("a,b\n1,2\n")));
  {
    ResultsFile f;
    f.resume(path, mark);
    f.append("5,6\n");
  }
  EXPECT_EQ(test::read_file(path), "a,b\n1,2\n5,6\n");

  write(path, "a,b\n9,2\n");  // changed after the checkpoint
  ResultsFile f;
  try {
    f.resume(path, mark);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("differ from what the checkpoint recorded"), std::string::npos) << e.what();
  }
  write(path, "a,b\n");
  EXPECT_THROW(f.resume(path, mark), InputError);
  EXPECT_THROW(f.resume(dir.file("missing.csv"), mark), InputError);
}

TEST(ResultsFile, AFifoInPlaceOfAResultsFileIsRefusedAtOnce) {
  // Opened as a file, a FIFO would block the resume's first read (or write) with no end.
  const test::TempDir dir;
  const std::string path = dir.file("g.csv");
  ASSERT_EQ(::mkfifo(path.c_str(), 0644), 0);
  ResultsFile f;
  for (const auto& open :
       std::vector<std::function<void()>>{[&] {
                                            f.resume(path, FileMark{4, kFnvOffset});
                                          },
                                          [&] { f.resume_rows(path, 1, "a,b\n"); }, [&] { f.create(path, "a,b\n"); }}) {
    try {
      open();
      ADD_FAILURE() << "a FIFO was opened as a results file";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path + ": is not a regular file"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace evovox::experiment
