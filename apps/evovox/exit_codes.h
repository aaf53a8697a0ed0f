// The exit status of every command, one table for all (README.md, "Exit codes";
// docs/reliability.md, "Exit codes").
#pragma once

namespace evovox::app {

enum ExitCode : int {
  kExitOk = 0,
  kExitBadInput = 1,    // bad input or usage (InputError, a command-line error, a refused limit)
  kExitDiverged = 2,    // a simulation diverged (simulate, evaluate); its results are still printed
  kExitOutput = 3,      // an output could not be written (OutputError)
  kExitInUse = 4,       // the results folder is in use by another process (InUseError)
  kExitInternal = 5,    // anything else: out of memory, a bug
  kExitIncomplete = 6,  // evolve stopped by --stop-after: every run checkpointed, --resume continues
};

}  // namespace evovox::app
