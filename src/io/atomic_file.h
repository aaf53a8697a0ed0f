// A file that appears only when complete: written to PATH.tmp, fsync'ed and renamed on commit().
// If commit() is never reached (an error, a crash), the temporary file is removed and PATH is
// untouched, so no half-written output is left behind.
#pragma once
#include <cstdio>
#include <string>

namespace evovox::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws InputError if it cannot be created
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* get() { return file_; }
  void write(const std::string& text);
  void commit();  // throws InputError on a write, sync or rename failure

 private:
  std::string path_, temp_path_;
  std::FILE* file_ = nullptr;
};

// Writes `text` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace evovox::io
