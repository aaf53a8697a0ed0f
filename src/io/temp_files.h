// Files that must not outlive the process (temporary outputs, lock files, private temporary folders:
// io/temp_folder.h): each one is remembered while it exists (up to 256 at once), and SIGTERM,
// SIGINT or SIGHUP removes every remembered file, then every remembered (by then empty) folder,
// before the process ends by the signal
// (docs/reliability.md, "Outputs"). SIGKILL cannot be caught; what it leaves is named
// PATH.tmp-PID-N, and the PID says whose it was.
#pragma once
#include <string>

namespace evovox::io {

// Returns a slot to forget() it by, or -1 if every slot is taken (the file is then only removed on
// the normal paths).
int remember_temp_file(const std::string& path);
void forget_temp_file(int slot);

// Installs the signal handlers; called once, from main.
void remove_temp_files_on_signals();

// Whether the process `pid` still runs (kill(pid, 0)); stale temporaries are those whose writer is gone.
bool process_alive(long pid);

}  // namespace evovox::io
