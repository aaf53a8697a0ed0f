// An exclusive lock on a folder for as long as the object lives (docs/reliability.md, "Locking"):
// flock on FOLDER/.lock, which holds the PID of the process that has it. A second process is
// refused at once with an InUseError "FOLDER: in use by process N". The kernel drops the
// lock when the process ends, however it ends, so a lock is never stale; the file is removed when
// the lock is released normally or by SIGTERM, SIGINT or SIGHUP (io/temp_files.h), and one left by
// a killed process (SIGKILL) is simply locked again. A symbolic link in the place of FOLDER/.lock
// is refused (OutputError), never followed.
#pragma once
#include <string>

namespace evovox::io {

class FolderLock {
 public:
  explicit FolderLock(std::string folder);  // the folder must exist; throws InUseError, OutputError
  ~FolderLock();
  FolderLock(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  FolderLock& operator=(FolderLock&&) = delete;

  const std::string& folder() const { return folder_; }
  // Whether FOLDER/.lock is still the file this lock holds: false once the folder (or the file)
  // was deleted, moved or replaced, after which the folder is no longer this process's to write.
  bool held() const;

 private:
  [[noreturn]] void refuse_held();
  std::string folder_;
  int fd_ = -1;
  int slot_ = -1;  // io/temp_files.h
};

// The PID written in FOLDER/.lock by the process holding it, or 0 if none holds it.
long lock_holder(const std::string& folder);

}  // namespace evovox::io
