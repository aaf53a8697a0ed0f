// An append-only results file (CSV) that a checkpoint can vouch for: it keeps its length and a
// running FNV-1a hash of its bytes; the checkpoint records both, and resuming a run checks that
// the file still starts with exactly those bytes and cuts off whatever a killed run wrote after
// its last checkpoint. sync() makes the bytes durable before the checkpoint that names them.
#pragma once
#include <cstdint>
#include <string>

namespace evovox::experiment {

struct FileMark {
  std::uint64_t bytes = 0;
  std::uint64_t hash = 0;
  friend bool operator==(const FileMark&, const FileMark&) = default;
};

class ResultsFile {
 public:
  ResultsFile() = default;
  ~ResultsFile();
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  // Creates or empties `path` and writes `header`.
  void create(const std::string& path, const std::string& header);
  // Opens `path` to continue after `mark`: throws InputError if the file is missing, shorter
  // than mark.bytes, or its first mark.bytes bytes do not hash to mark.hash; then truncates it there.
  void resume(const std::string& path, const FileMark& mark);

  // For a file the checkpoint does not vouch for (timing.csv, whose content depends on the
  // machine): keeps the header and the complete rows whose first field, a generation, is at most
  // `generation`, cuts the rest; a missing file is created with `header`.
  void resume_rows(const std::string& path, int generation, const std::string& header);

  void append(const std::string& text);
  void sync();  // fsync; throws InputError
  FileMark mark() const { return mark_; }
  const std::string& path() const { return path_; }

 private:
  void close();
  std::string path_;
  int fd_ = -1;
  FileMark mark_;
};

}  // namespace evovox::experiment
