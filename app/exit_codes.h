// The exit codes of hphs-sim, in one place: main() returns them, the
// README and --help list them, batch reads its children's.
#pragma once

namespace hphs {

enum class ExitCode : int {
  kComplete = 0,     // the run ended complete; other commands: success
  kError = 1,        // an output could not be written (full disk, ...) or an internal error
  kInput = 2,        // bad input or usage: a file, a key, a flag, an output path
  kTimeout = 3,      // the run hit --max-time
  kStuck = 4,        // the run gained no explorable area for sim.stuck_timeout_s
  kRegression = 5,   // check: a run broke a regression limit
  kSigint = 130,     // interrupted by SIGINT; nothing was written
  kSigterm = 143,    // interrupted by SIGTERM; nothing was written
};

constexpr int exit_code(ExitCode c) { return static_cast<int>(c); }

// The table for --help and the README.
constexpr const char* kExitCodeHelp =
    "Exit codes: 0 complete (or success), 1 an output could not be written or an internal error,\n"
    "2 bad input or usage, 3 timeout, 4 stuck, 5 regression limits broken (check),\n"
    "130 / 143 interrupted by SIGINT / SIGTERM (nothing written).";

}  // namespace hphs
