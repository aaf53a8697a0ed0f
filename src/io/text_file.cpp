#include "io/text_file.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "base/error.h"

namespace evovox::io {
namespace {

[[noreturn]] void refuse_input(const std::string& path, const std::string& why) { throw InputError(path + ": " + why); }

struct FdCloser {
  int fd;
  ~FdCloser() { ::close(fd); }
};

// The path opened without waiting: a FIFO opens at once, writer or not (O_NONBLOCK), and a
// directory, block device or socket is refused (there is nothing in them to read as text).
int open_input(const std::string& path, const std::string& what) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) refuse_input(path, "cannot read " + what + ": " + std::strerror(errno));
  struct stat info {};
  if (::fstat(fd, &info) == 0 && !S_ISREG(info.st_mode) && !S_ISFIFO(info.st_mode) && !S_ISCHR(info.st_mode)) {
    ::close(fd);
    refuse_input(path,
                 S_ISDIR(info.st_mode) ? "is a directory, not " + what : "is a block device or socket, not " + what);
  }
  return fd;
}

// Waits up to kInputWaitMs for the next bytes (or the end) of a FIFO or device: a FIFO that no
// process writes is an error, not a wait without end. A regular file is always ready.
void wait_readable(int fd, const std::string& path, const std::string& what) {
  pollfd p{fd, POLLIN, 0};
  int n;
  while ((n = ::poll(&p, 1, kInputWaitMs)) < 0 && errno == EINTR) {
  }
  if (n == 0)
    refuse_input(path, "no data came in " + std::to_string(kInputWaitMs / 1000) + " s (" + what +
                           " is a FIFO or device that no process writes)");
}

}  // namespace

std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  const FdCloser file{open_input(path, what)};
  std::string content;
  char buffer[65536];
  for (;;) {
    wait_readable(file.fd, path, what);
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    if (n < 0) refuse_input(path, "cannot read " + what + ": " + std::strerror(errno));
    if (n == 0) return content;
    if (content.size() + static_cast<std::size_t>(n) > max_bytes)
      refuse_input(path, "larger than the " + std::to_string(max_bytes >> 20) + " MiB that " + what + " may hold");
    content.append(buffer, static_cast<std::size_t>(n));
  }
}

}  // namespace evovox::io
