// Outputs that appear only when complete (docs/reliability.md, "Outputs"). A regular file (or a
// new name) is written to a temporary file of its own in the same folder, PATH.tmp-PID-N, then
// fsync'ed and renamed over PATH on commit(); if commit() is never reached (an error, a crash, a
// signal: io/temp_files.h), the temporary file is removed and PATH is untouched. A symbolic link
// is followed: its final target is replaced, the link kept. A character device (/dev/null) or a
// FIFO is written through, in place: nothing there can be replaced. A directory, a block device
// or a socket is refused. Every failure is an OutputError naming the path. A file that is replaced
// keeps its permissions and, where the process may set it, its owner and group.
//
// Links::Refuse is for the files inside a results folder, which the user did not name one by one
// (checkpoints, configs, best robots): a symbolic link there is refused, never followed, so a link
// planted in a shared folder cannot make evovox replace the file it points to.
#pragma once
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace evovox::io {

enum class Links { Follow, Refuse };

class AtomicFile {
 public:
  explicit AtomicFile(std::string path, Links links = Links::Follow);  // throws OutputError if it cannot be created
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::FILE* get() { return file_; }
  void write(const std::string& text);
  void write(const char* data, std::size_t size);
  void commit();  // throws OutputError on a write, sync or rename failure

 private:
  void open_temporary();
  void open_in_place();
  std::string path_, target_, temp_path_;  // target_: the link's final target; temp_path_ empty: in place
  std::FILE* file_ = nullptr;
  int temp_slot_ = -1;
  int write_errno_ = 0;  // of the first failed write
};

// Writes `text` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& text, Links links = Links::Follow);

// Removes the temporary files (NAME.tmp-PID-N) that writers killed before they could remove them
// left in `folder` and the folders below it (an MPI job aborted by a time-out ends rank 0 with its
// other runs' writes in flight), and returns how many. Only for a folder whose writers this process
// excludes (a run folder it holds the lock of): any such file there is a leftover.
int remove_leftover_temporaries(const std::string& folder);

// Checks, before any work, that no two outputs of one command are the same file (`--record X
// --video X`, or a link to X): throws OutputError naming both options. `outputs` holds (option, path)
// pairs; empty paths (not asked for) and devices or FIFOs (written through, never replaced) pass.
void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

// The OutputError for a symbolic link where a results folder's file must be (Links::Refuse; the
// results files and locks, opened with O_NOFOLLOW, give ELOOP).
[[noreturn]] void refuse_link(const std::string& path);

// Makes the folders of `relative` under `base` (which exists) one by one, refusing (refuse_link) a
// symbolic link in the place of any of them: a link planted as a results folder's subfolder
// (best/ground) would carry its files elsewhere.
void make_folders_without_links(const std::string& base, const std::string& relative);

// Checks, before any work, that `path` can be written as above: throws OutputError if it names a
// directory or a block device or socket, or if its folder is missing or not writable. `what`
// names the option in the message (e.g. "--record").
void check_output_path(const std::string& path, const std::string& what);

}  // namespace evovox::io
