// Output folders that cannot destroy what a user had.
//
// A run (--out), a debug recording (--debug-dir) and a batch (batch --out)
// each write into a folder of their own. The rules, checked before any
// simulation runs:
//   - the path is normalised (a trailing slash, `x/..`); the file-system
//     root, the current folder and any folder above it are refused, and so
//     is an existing file;
//   - an existing folder is refused unless the user says --overwrite, and
//     even then only a folder that hphs-sim itself wrote for the same
//     purpose (it holds a `.hphs-sim` marker naming the kind) is replaced;
//   - one writer per folder: an flock(2) on `PATH.lock` beside it, held for
//     the whole run; a second writer gets a clear error, and the lock dies
//     with its process (no stale locks after a kill);
//   - the new output is written into `PATH.partial` and moved into place by
//     commit() only once it is whole; with --overwrite the old folder is
//     swapped out atomically (renameat2 RENAME_EXCHANGE) and only then
//     removed. Anything else (an error, a signal) removes PATH.partial.
// Path problems are InputError (exit 2); failing writes are OutputError.
#pragma once

#include <string>

namespace hphs {

enum class OutputKind { kRun, kDebug, kBatch };

// The marker file inside every folder hphs-sim writes.
constexpr const char* kMarkerName = ".hphs-sim";
// The marker's text for a kind ("hphs-sim run\n", ...).
std::string marker_text(OutputKind kind);
// True if `dir` holds a marker of that kind.
bool has_marker(const std::string& dir, OutputKind kind);

// The absolute, normalised form of a user's output path without trailing
// separator; throws InputError (naming `option`) for the root, the current
// folder or an ancestor of it, and an empty path.
std::string checked_output_path(const std::string& option, const std::string& path);

// An exclusive flock(2) on PATH.lock. Throws InputError naming `option`
// when another process holds it. Released (and the file removed) on
// destruction.
class OutputLock {
 public:
  OutputLock(const std::string& option, const std::string& path);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  // True if some live process holds the lock of `path` (for batch --resume).
  static bool held(const std::string& path);

 private:
  std::string file_;
  int fd_ = -1;
};

// Where the output for `target` is written before it is moved into place:
// "TARGET.partial" (the one spelling of that name).
inline std::string partial_path(const std::string& target) { return target + ".partial"; }

class OutputDir {
 public:
  // Validates `path` (see above), takes its lock and creates PATH.partial
  // with the marker. Throws InputError or OutputError.
  OutputDir(const std::string& option, const std::string& path, OutputKind kind, bool overwrite);
  ~OutputDir();  // discard() unless committed
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::string& target() const { return target_; }
  // The folder to write into until commit().
  const std::string& partial() const { return partial_; }
  // Moves the finished output into place; throws OutputError.
  void commit();
  // Removes PATH.partial (idempotent).
  void discard();

 private:
  std::string option_, target_, partial_;
  OutputKind kind_;
  bool overwrite_;
  bool open_ = false;
  OutputLock lock_;
};

// A batch's folder: created with its marker if missing; an existing one
// must carry the batch marker (or be empty) and needs --resume or
// --overwrite. Holds the folder's lock while alive.
class BatchDir {
 public:
  BatchDir(const std::string& option, const std::string& path, bool resume, bool overwrite);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  OutputLock lock_;
};

// A name that can be one folder under runs/: letters, digits, '_', '-'
// and '.', 1 to 100 of them, not starting with '.' (so never "." or "..",
// never a path). Batch labels and scene names are checked with it.
bool is_folder_name(const std::string& name);

// For single files (convert OUT, generate --out, --emit-jobs, --video):
// refuses an existing folder, and an existing file unless `overwrite`.
// Throws InputError naming `option`.
void check_output_file(const std::string& option, const std::string& path, bool overwrite);

}  // namespace hphs
