#include "io/temp_files.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>

namespace evovox::io {
namespace {

constexpr int kSlots = 256;
enum SlotState : int { kFree = 0, kFilling = 1, kHeld = 2 };

// Fixed storage: the signal handler may only read memory that no allocation can move.
char slot_paths[kSlots][PATH_MAX];
std::atomic<int> slot_state[kSlots];

// Files first, then folders (io/temp_folder.h), emptied by then: unlink fails on a folder and rmdir
// on a file, so two passes need no record of which is which. Both are async-signal-safe.
void remove_and_reraise(int signal_number) {
  for (int i = 0; i < kSlots; ++i)
    if (slot_state[i].load() == kHeld) ::unlink(slot_paths[i]);
  for (int i = 0; i < kSlots; ++i)
    if (slot_state[i].load() == kHeld) ::rmdir(slot_paths[i]);
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

}  // namespace

int remember_temp_file(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!slot_state[i].compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(slot_paths[i], path.c_str(), path.size() + 1);
    slot_state[i].store(kHeld);
    return i;
  }
  return -1;
}

void forget_temp_file(int slot) {
  if (slot >= 0 && slot < kSlots) slot_state[slot].store(kFree);
}

void remove_temp_files_on_signals() {
  for (const int s : {SIGTERM, SIGINT, SIGHUP}) {
    struct sigaction now {};
    if (::sigaction(s, nullptr, &now) != 0 || now.sa_handler != SIG_DFL) continue;
    struct sigaction removal {};
    removal.sa_handler = remove_and_reraise;
    sigemptyset(&removal.sa_mask);
    ::sigaction(s, &removal, nullptr);
  }
}

bool process_alive(long pid) {
  if (pid <= 0 || pid > INT_MAX) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace evovox::io
