#include "io/text_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "base/error.h"

namespace evovox::io {
namespace {

[[noreturn]] void refuse_input(const std::string& path, const std::string& why) { throw InputError(path + ": " + why); }

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) refuse_input(path, "is a directory, not " + what);
  const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) refuse_input(path, "cannot read " + what + ": " + std::strerror(errno));
  std::string content;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0;) {
    if (content.size() + n > max_bytes)
      refuse_input(path, "larger than the " + std::to_string(max_bytes >> 20) + " MiB that " + what + " may hold");
    content.append(buffer, n);
  }
  if (std::ferror(file.get())) refuse_input(path, "cannot read " + what + ": " + std::strerror(errno));
  return content;
}

}  // namespace evovox::io
