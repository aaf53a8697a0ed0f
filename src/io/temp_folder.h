// A private folder for temporary files that are not outputs of their own (the trajectory a video is
// drawn from, ffmpeg's video and log before the video is put in place): made by mkdtemp, so its
// name cannot be foreseen and nothing can be planted in it (mode 0700, created exclusively), and
// removed with every file named by file() when the object goes or SIGTERM, SIGINT or SIGHUP end the
// process (io/temp_files.h; docs/reliability.md, "Outputs").
#pragma once
#include <string>
#include <vector>

namespace evovox::io {

class TempFolder {
 public:
  // PARENT/PREFIXxxxxxx; throws OutputError naming `what` if it cannot be made.
  TempFolder(const std::string& parent, const std::string& prefix, const std::string& what);
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::string& path() const { return path_; }
  // The path of NAME in the folder, removed with it (also by a signal).
  std::string file(const std::string& name);

 private:
  std::string path_;
  std::vector<std::string> files_;
  std::vector<int> slots_;  // io/temp_files.h: the folder's, then its files'
};

}  // namespace evovox::io
