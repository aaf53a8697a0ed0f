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

// Installs the signal handlers, once, from main and when the Python module is imported: on each of
// SIGTERM, SIGINT and SIGHUP that is left at its default (it would end the process). One that is
// ignored (nohup's SIGHUP, a background job's SIGINT) or handled (Python's SIGINT, which raises
// KeyboardInterrupt and unwinds, removing the files on the way) is left as it is.
void remove_temp_files_on_signals();

// Whether the process `pid` still runs (kill(pid, 0)); stale temporaries are those whose writer is gone.
bool process_alive(long pid);

}  // namespace evovox::io
