#include "atomic_file.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include "base/error.h"
#include "io/temp_files.h"

namespace evovox::io {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned> temp_counter{0};

[[noreturn]] void refuse_output(const std::string& path, const std::string& why) {
  throw OutputError(path + ": " + why);
}

// The file a write to `path` lands in: symbolic links followed to their final target.
std::string link_target(const std::string& path) {
  fs::path p = path;
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p.string();
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) refuse_output(path, "cannot read the symbolic link: " + ec.message());
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  refuse_output(path, "too many levels of symbolic links");
}

enum class Kind { Replace, InPlace };

// How `path` is written; refuses what cannot be written (the header says which). stat follows
// every link, /proc's too (/dev/stdout into a pipe), which read_symlink cannot.
Kind kind_of(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return Kind::Replace;  // a new file (or a link to one)
  if (S_ISREG(info.st_mode)) return Kind::Replace;
  if (S_ISCHR(info.st_mode) || S_ISFIFO(info.st_mode)) return Kind::InPlace;
  if (S_ISDIR(info.st_mode)) refuse_output(path, "is a directory; expected a file name");
  refuse_output(path, "is a block device or socket; evovox writes regular files, character devices and FIFOs");
}

void check_folder(const std::string& path, const std::string& target) {
  const fs::path parent = fs::path(target).parent_path();
  const std::string folder = parent.empty() ? "." : parent.string();
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0) refuse_output(path, "the folder " + folder + " does not exist");
  if (!S_ISDIR(info.st_mode)) refuse_output(path, folder + " is not a folder");
  if (::access(folder.c_str(), W_OK) != 0)
    refuse_output(path, "cannot write in the folder " + folder + ": " + std::strerror(errno));
}

// Flushes, optionally syncs, and closes: 0, or the errno of the first failure.
int close_written(std::FILE* file, bool sync) {
  errno = 0;
  int err = 0;
  if (std::fflush(file) != 0 || std::ferror(file)) err = errno ? errno : EIO;
  else if (sync && ::fsync(::fileno(file)) != 0) err = errno;
  if (std::fclose(file) != 0 && err == 0) err = errno;
  return err;
}

// The permissions, owner and group of the file replaced, given to its replacement: a 0600 file
// stays 0600. The owner first (chown may clear set-id bits); a process that may not give the file
// to its owner (not root) leaves it its own.
void keep_mode_and_owner(int fd, const std::string& target) {
  struct stat old {};
  if (::stat(target.c_str(), &old) != 0 || !S_ISREG(old.st_mode)) return;
  if (::fchown(fd, old.st_uid, old.st_gid) != 0 && ::fchown(fd, static_cast<uid_t>(-1), old.st_gid) != 0) {
    // Not permitted: the process's own owner and group, as for a new file.
  }
  if (::fchmod(fd, old.st_mode & 07777) != 0) {
    // A file system without permissions (a FAT stick): the replacement has the default ones.
  }
}

bool is_link(const std::string& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0 && S_ISLNK(info.st_mode);
}

}  // namespace

void refuse_link(const std::string& path) {
  refuse_output(path, "is a symbolic link; a file inside a results folder is not written through a link (remove it)");
}

void make_folders_without_links(const std::string& base, const std::string& relative) {
  std::filesystem::path folder = base;
  for (const std::filesystem::path& part : std::filesystem::path(relative)) {
    folder /= part;
    std::error_code ec;
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(folder, ec))) refuse_link(folder.string());
    if (!std::filesystem::create_directory(folder, ec) && ec) {
      throw OutputError(folder.string() + ": cannot create the folder: " + ec.message());
    }
  }
}

namespace {

// NAME.tmp-PID-N as temp_name() makes it.
bool is_temporary_name(const std::string& name) {
  const std::size_t at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0) return false;
  const std::string rest = name.substr(at + 5);
  const std::size_t dash = rest.find('-');
  const auto digits = [](const std::string& t) {
    return !t.empty() && t.find_first_not_of("0123456789") == std::string::npos;
  };
  return dash != std::string::npos && digits(rest.substr(0, dash)) && digits(rest.substr(dash + 1));
}

}  // namespace

int remove_leftover_temporaries(const std::string& folder) {
  int removed = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code entry;
    if (it->is_symlink(entry) || !it->is_regular_file(entry)) continue;
    if (is_temporary_name(it->path().filename().string()) && fs::remove(it->path(), entry)) ++removed;
  }
  return removed;
}

void check_output_path(const std::string& path, const std::string& what) {
  if (path.empty()) throw OutputError(what + ": expected a file name");
  if (kind_of(path) == Kind::Replace) check_folder(path, link_target(path));
}

void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::vector<std::pair<std::string, fs::path>> files;  // (option, the file it replaces)
  for (const auto& [what, path] : outputs) {
    if (path.empty() || kind_of(path) != Kind::Replace) continue;
    std::error_code ec;
    const fs::path file = fs::weakly_canonical(fs::absolute(link_target(path)), ec);
    if (ec) continue;  // check_output_path says what is wrong with it
    for (const auto& [other, seen] : files)
      if (seen == file) refuse_output(path, what + " names the same file as " + other + "; give each output its own");
    files.emplace_back(what, file);
  }
}

AtomicFile::AtomicFile(std::string path, Links links) : path_(std::move(path)) {
  if (links == Links::Refuse && is_link(path_)) refuse_link(path_);
  if (kind_of(path_) == Kind::InPlace) {
    open_in_place();
  } else {
    target_ = link_target(path_);
    open_temporary();
  }
}

// TARGET.tmp-PID-N, the target's name cut so that the whole stays within NAME_MAX (255 bytes): a
// valid name of 250 bytes gets a temporary of its own too (the PID and counter keep it unique).
std::string temp_name(const std::string& target) {
  const std::string suffix = ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(temp_counter++);
  const fs::path p = target;
  std::string name = p.filename().string();
  if (name.size() + suffix.size() > NAME_MAX) name.resize(NAME_MAX - suffix.size());
  return (p.parent_path() / (name + suffix)).string();
}

void AtomicFile::open_temporary() {
  check_folder(path_, target_);
  temp_path_ = temp_name(target_);
  const int fd = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) refuse_output(path_, std::string("cannot create file: ") + std::strerror(errno));
  temp_slot_ = remember_temp_file(temp_path_);
  keep_mode_and_owner(fd, target_);
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    ::close(fd);
    std::remove(temp_path_.c_str());
    refuse_output(path_, std::string("cannot create file: ") + std::strerror(errno));
  }
}

// A FIFO that no process reads gets kFifoWaitMs for a reader to come (a `cat FIFO &` started just
// before), then is an error, instead of a wait without end.
constexpr int kFifoWaitMs = 5000;

void AtomicFile::open_in_place() {
  int fd = -1;
  for (int waited = 0;
       (fd = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC)) < 0 && errno == ENXIO && waited < kFifoWaitMs;
       waited += 50)
    ::usleep(50 * 1000);
  if (fd < 0) {
    refuse_output(path_, errno == ENXIO ? std::string("is a FIFO that no process reads (none came in 5 s)")
                                        : std::string("cannot open for writing: ") + std::strerror(errno));
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    ::close(fd);
    refuse_output(path_, std::string("cannot open for writing: ") + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (!file_) return;
  std::fclose(file_);
  if (!temp_path_.empty()) std::remove(temp_path_.c_str());
  forget_temp_file(temp_slot_);
}

// The errno of the first failed write is kept: by commit() stdio knows only that one failed
// (a full disk would read "Input/output error").
void AtomicFile::write(const char* data, std::size_t size) {
  if (std::fwrite(data, 1, size, file_) != size && write_errno_ == 0) write_errno_ = errno ? errno : EIO;
}

void AtomicFile::write(const std::string& text) { write(text.data(), text.size()); }

void AtomicFile::commit() {
  const bool in_place = temp_path_.empty();
  // A device or FIFO has nothing to sync (fsync on /dev/null fails with EINVAL).
  int err = close_written(std::exchange(file_, nullptr), !in_place);
  if (err != 0 && write_errno_ != 0) err = write_errno_;
  if (err == 0 && !in_place && std::rename(temp_path_.c_str(), target_.c_str()) != 0) err = errno;
  if (err != 0 && !in_place) std::remove(temp_path_.c_str());
  forget_temp_file(temp_slot_);
  if (err != 0) refuse_output(path_, std::string("cannot write file: ") + std::strerror(err));
}

void write_file_atomic(const std::string& path, const std::string& text, Links links) {
  AtomicFile f(path, links);
  f.write(text);
  f.commit();
}

}  // namespace evovox::io
