#include "io/temp_folder.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "base/error.h"
#include "io/temp_files.h"

namespace evovox::io {

TempFolder::TempFolder(const std::string& parent, const std::string& prefix, const std::string& what) {
  std::string pattern = (std::filesystem::path(parent.empty() ? "." : parent) / (prefix + "XXXXXX")).string();
  if (!::mkdtemp(pattern.data()))
    throw OutputError(what + ": cannot make a temporary folder in " + parent + ": " + std::strerror(errno));
  path_ = pattern;
  slots_.push_back(remember_temp_file(path_));
}

std::string TempFolder::file(const std::string& name) {
  files_.push_back((std::filesystem::path(path_) / name).string());
  slots_.push_back(remember_temp_file(files_.back()));
  return files_.back();
}

TempFolder::~TempFolder() {
  for (const std::string& f : files_) ::unlink(f.c_str());
  ::rmdir(path_.c_str());
  for (const int slot : slots_) forget_temp_file(slot);
}

}  // namespace evovox::io
