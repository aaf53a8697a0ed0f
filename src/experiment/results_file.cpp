#include "experiment/results_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "base/text.h"
#include "base/error.h"
#include "io/atomic_file.h"

namespace evovox::experiment {

namespace {
[[noreturn]] void os_error(const std::string& path, const std::string& what) {
  if (errno == ELOOP) io::refuse_link(path);  // O_NOFOLLOW: a link planted in the run folder
  throw InputError(path + ": cannot " + what + ": " + std::strerror(errno));
}

// Every file of a run folder is opened without following a link (docs/reliability.md, "Outputs"),
// and must be a regular file: a FIFO planted in its place would block the first read or write for
// good. O_NONBLOCK lets such a FIFO open at once, so it can be refused; it is cleared for the file.
int open_here(const std::string& path, int flags) {
  const auto refuse = [&] {
    throw InputError(path + ": is not a regular file (a run's results file is one); move it away to resume");
  };
  const int fd = ::open(path.c_str(), flags | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK, 0644);
  if (fd < 0 && errno == ENXIO) refuse();  // a FIFO opened for writing with no reader
  if (fd < 0) return fd;
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    refuse();
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}
}  // namespace

ResultsFile::~ResultsFile() { close(); }

void ResultsFile::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

void ResultsFile::create(const std::string& path, const std::string& header) {
  close();
  path_ = path;
  fd_ = open_here(path, O_WRONLY | O_CREAT | O_TRUNC);
  if (fd_ < 0) os_error(path, "create the file");
  mark_ = {0, kFnvOffset};
  append(header);
}

void ResultsFile::resume(const std::string& path, const FileMark& mark) {
  close();
  path_ = path;
  fd_ = open_here(path, O_RDWR);
  if (fd_ < 0) {
    if (errno == ENOENT) {
      throw InputError(path + ": missing, but the checkpoint says it holds " + std::to_string(mark.bytes) +
                       " bytes; cannot resume");
    }
    os_error(path, "open the file");
  }
  std::uint64_t hash = kFnvOffset, read_bytes = 0;
  std::vector<char> buffer(1 << 16);
  while (read_bytes < mark.bytes) {
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(buffer.size(), mark.bytes - read_bytes));
    const ssize_t n = ::read(fd_, buffer.data(), want);
    if (n < 0) os_error(path, "read the file");
    if (n == 0) break;
    hash = fnv1a(buffer.data(), static_cast<std::size_t>(n), hash);
    read_bytes += static_cast<std::uint64_t>(n);
  }
  if (read_bytes < mark.bytes) {
    throw InputError(path + ": holds " + std::to_string(read_bytes) + " bytes, fewer than the " +
                     std::to_string(mark.bytes) +
                     " the checkpoint vouches for; it was changed after the "
                     "checkpoint, cannot resume");
  }
  if (hash != mark.hash) {
    throw InputError(path + ": its first " + std::to_string(mark.bytes) +
                     " bytes differ from what the checkpoint recorded (hash " + hex64(hash) + ", expected " +
                     hex64(mark.hash) + "); it was changed after the checkpoint, cannot resume");
  }
  if (::ftruncate(fd_, static_cast<off_t>(mark.bytes)) != 0) os_error(path, "truncate the file");
  if (::lseek(fd_, static_cast<off_t>(mark.bytes), SEEK_SET) < 0) os_error(path, "seek in the file");
  mark_ = mark;
}

void ResultsFile::resume_rows(const std::string& path, int generation, const std::string& header) {
  close();
  path_ = path;
  std::string text;
  {
    const int in = open_here(path, O_RDONLY);
    if (in < 0) {
      if (errno != ENOENT) os_error(path, "open the file");
      create(path, header);
      return;
    }
    std::vector<char> buffer(1 << 16);
    for (ssize_t n; (n = ::read(in, buffer.data(), buffer.size())) != 0;) {
      if (n < 0) {
        ::close(in);
        os_error(path, "read the file");
      }
      text.append(buffer.data(), static_cast<std::size_t>(n));
    }
    ::close(in);
  }
  // The header, then rows while they are complete and not beyond `generation`.
  std::size_t keep = text.find('\n');
  if (keep == std::string::npos) {
    create(path, header);
    return;
  }
  ++keep;
  while (keep < text.size()) {
    const std::size_t end = text.find('\n', keep);
    if (end == std::string::npos) break;
    long g = -1;
    if (std::sscanf(text.c_str() + keep, "%ld", &g) != 1 || g > generation) break;
    keep = end + 1;
  }
  fd_ = open_here(path, O_RDWR);
  if (fd_ < 0) os_error(path, "open the file");
  if (::ftruncate(fd_, static_cast<off_t>(keep)) != 0) os_error(path, "truncate the file");
  if (::lseek(fd_, static_cast<off_t>(keep), SEEK_SET) < 0) os_error(path, "seek in the file");
  mark_ = {keep, fnv1a(text.data(), keep)};
}

void ResultsFile::append(const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      os_error(path_, "write the file");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  mark_.hash = fnv1a(text, mark_.hash);
  mark_.bytes += text.size();
}

void ResultsFile::sync() {
  if (fd_ >= 0 && ::fsync(fd_) != 0) os_error(path_, "sync the file");
}

}  // namespace evovox::experiment
