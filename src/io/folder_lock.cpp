#include "io/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include "base/error.h"
#include "io/atomic_file.h"
#include "io/temp_files.h"

namespace evovox::io {
namespace {

std::string lock_path(const std::string& folder) { return (std::filesystem::path(folder) / ".lock").string(); }

long read_pid(int fd) {
  char text[32] = {};
  const ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  return n > 0 ? std::strtol(text, nullptr, 10) : 0;
}

void write_pid(int fd) {
  const std::string text = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
    // The lock holds without the PID; only the message of a refused process would lack it.
  }
}

}  // namespace

namespace {

// Whether `fd` is still the file at `path`: a holder that ends unlinks the file, and a process that
// opened it just before then holds a lock on a file nobody else sees; it must open the new one.
bool still_linked(int fd, const std::string& path) {
  struct stat opened {
  }, named{};
  return ::fstat(fd, &opened) == 0 && ::stat(path.c_str(), &named) == 0 && opened.st_ino == named.st_ino &&
         opened.st_dev == named.st_dev;
}

}  // namespace

FolderLock::FolderLock(std::string folder) : folder_(std::move(folder)) {
  const std::string path = lock_path(folder_);
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    // O_NOFOLLOW: a link planted as the lock would have its target truncated to our PID.
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno == ELOOP) refuse_link(path);
    if (fd_ < 0) throw OutputError(path + ": cannot create the lock file: " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) refuse_held();
    if (!still_linked(fd_, path)) fd_ = (::close(fd_), -1);
  }
  if (fd_ < 0) throw OutputError(path + ": cannot lock: the lock file keeps being replaced");
  write_pid(fd_);
  slot_ = remember_temp_file(path);  // SIGTERM removes it as a normal end does (io/temp_files.h)
}

void FolderLock::refuse_held() {
  const int err = errno;
  const long pid = read_pid(fd_);
  ::close(fd_);
  fd_ = -1;
  if (err != EWOULDBLOCK) throw OutputError(lock_path(folder_) + ": cannot lock: " + std::strerror(err));
  throw InUseError(folder_ + ": in use by process " + (pid > 0 ? std::to_string(pid) : "?") +
                   " (its lock: " + lock_path(folder_) + "); wait for it to end");
}

FolderLock::FolderLock(FolderLock&& other) noexcept
    : folder_(std::move(other.folder_)), fd_(std::exchange(other.fd_, -1)), slot_(std::exchange(other.slot_, -1)) {}

// The file goes first, while the lock is held: a process that opened it meanwhile sees it unlinked.
FolderLock::~FolderLock() {
  if (fd_ < 0) return;
  ::unlink(lock_path(folder_).c_str());
  forget_temp_file(slot_);
  ::close(fd_);
}

bool FolderLock::held() const { return fd_ >= 0 && still_linked(fd_, lock_path(folder_)); }

long lock_holder(const std::string& folder) {
  const int fd = ::open(lock_path(folder).c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return 0;
  long pid = 0;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK) pid = read_pid(fd);
  else ::flock(fd, LOCK_UN);
  ::close(fd);
  return pid;
}

}  // namespace evovox::io
