#include "app/output_dir.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/core/file_io.h"
#include "sim/core/yaml_reader.h"

namespace hphs {

namespace fs = std::filesystem;

namespace {

const char* kind_word(OutputKind k) {
  switch (k) {
    case OutputKind::kRun:
      return "run";
    case OutputKind::kDebug:
      return "debug";
    case OutputKind::kBatch:
      return "batch";
  }
  return "run";
}

bool is_within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin(), o = outer.begin();
  for (; o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

// Checks that need no lock; creates the parent folders (they are ours).
std::string precheck(const std::string& option, const std::string& path, OutputKind kind, bool overwrite) {
  std::string target = checked_output_path(option, path);
  std::error_code ec;
  fs::file_status st = fs::symlink_status(target, ec);
  if (fs::exists(st) && !fs::is_directory(st)) {
    throw InputError(option + ": " + path + " is an existing file, not a folder; give a folder that does not exist");
  }
  if (fs::is_directory(st)) {
    if (!overwrite) {
      throw InputError(option + ": " + path +
                       " already exists; give a new folder, or --overwrite to replace an earlier hphs-sim " +
                       kind_word(kind) + " output");
    }
    if (!has_marker(target, kind)) {
      throw InputError(option + ": " + path + " was not written by hphs-sim as a " + kind_word(kind) +
                       " output (no " + kMarkerName + " marker inside); it is left untouched");
    }
  }
  fs::create_directories(fs::path(target).parent_path(), ec);
  if (ec) throw InputError(option + ": " + fs::path(target).parent_path().string() + ": cannot create folder: " + ec.message());
  return target;
}

}  // namespace

std::string marker_text(OutputKind kind) { return std::string("hphs-sim ") + kind_word(kind) + "\n"; }

bool has_marker(const std::string& dir, OutputKind kind) {
  std::ifstream in(fs::path(dir) / kMarkerName, std::ios::binary);
  if (!in) return false;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text == marker_text(kind);
}

std::string checked_output_path(const std::string& option, const std::string& path) {
  if (path.empty()) throw InputError(option + ": the path is empty");
  std::error_code ec;
  fs::path abs = fs::absolute(fs::path(path), ec).lexically_normal();
  if (ec) throw InputError(option + ": " + path + ": " + ec.message());
  while (!abs.empty() && abs.filename().empty() && abs != abs.root_path()) abs = abs.parent_path();
  if (abs == abs.root_path()) throw InputError(option + ": " + path + " is the file-system root");
  // Through symbolic links, as the kernel sees it.
  fs::path real = fs::weakly_canonical(abs, ec);
  if (ec) real = abs;
  fs::path cwd = fs::current_path(ec);
  if (!ec && is_within(cwd, real)) {
    throw InputError(option + ": " + path + " is the current folder or one above it; give a folder of its own");
  }
  return abs.string();
}

OutputLock::OutputLock(const std::string& option, const std::string& path) : file_(path + ".lock") {
  // The lock file is removed by its owner at the end, so a process may
  // lock an inode that was just unlinked: retry until the locked file is
  // the one the name points to.
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(os_error(option + ": " + file_, "cannot create the lock file"));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      char buf[32] = {0};
      ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK) {
        std::string pid = n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string("?");
        while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
        throw InputError(option + ": " + path + " is being written by another hphs-sim process (pid " + pid +
                         "); one writer per folder");
      }
      errno = err;
      throw InputError(os_error(option + ": " + file_, "cannot lock"));
    }
    struct stat a {}, b {};
    if (::fstat(fd_, &a) == 0 && ::stat(file_.c_str(), &b) == 0 && a.st_ino == b.st_ino && a.st_dev == b.st_dev) {
      std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd_, 0) == 0) {
        ssize_t ignored = ::pwrite(fd_, pid.data(), pid.size(), 0);
        (void)ignored;  // the pid is only for messages
      }
      return;
    }
    ::close(fd_);
    fd_ = -1;
  }
  throw InputError(option + ": " + file_ + ": cannot lock (the lock file keeps changing)");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(file_.c_str());  // while still holding it: see the constructor
  ::close(fd_);
}

bool OutputLock::held(const std::string& path) {
  const std::string file = path + ".lock";
  int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  bool busy = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return busy;
}

OutputDir::OutputDir(const std::string& option, const std::string& path, OutputKind kind, bool overwrite)
    : option_(option),
      target_(precheck(option, path, kind, overwrite)),
      partial_(partial_path(target_)),
      kind_(kind),
      overwrite_(overwrite),
      lock_(option, target_) {
  std::error_code ec;
  // Under the lock no other writer is alive: a .partial left here was
  // abandoned by a killed process. Only one that hphs-sim wrote is removed.
  if (fs::exists(fs::symlink_status(partial_, ec))) {
    if (!fs::is_directory(fs::symlink_status(partial_, ec)) || !has_marker(partial_, kind_)) {
      throw InputError(option_ + ": " + partial_ + " exists and was not written by hphs-sim; it is left untouched");
    }
    fs::remove_all(partial_, ec);
    if (ec) throw OutputError(partial_ + ": cannot remove an abandoned partial output: " + ec.message());
  }
  if (!fs::create_directory(partial_, ec) || ec) {
    throw InputError(option_ + ": " + partial_ + ": cannot create folder: " +
                     (ec ? ec.message() : std::string("it exists")));
  }
  open_ = true;
  try {
    write_file_atomic((fs::path(partial_) / kMarkerName).string(), marker_text(kind_));
  } catch (...) {
    discard();  // a throwing constructor runs no destructor
    throw;
  }
}

OutputDir::~OutputDir() { discard(); }

void OutputDir::discard() {
  if (!open_) return;
  open_ = false;
  std::error_code ec;
  fs::remove_all(partial_, ec);
}

void OutputDir::commit() {
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(target_, ec));
  if (!exists) {
    if (std::rename(partial_.c_str(), target_.c_str()) != 0) throw OutputError(os_error(target_, "cannot move the output into place"));
    open_ = false;
    return;
  }
  if (!overwrite_ || !fs::is_directory(fs::symlink_status(target_, ec)) || !has_marker(target_, kind_)) {
    // Something else appeared there while the run went on: keep both.
    open_ = false;
    throw OutputError(target_ + ": appeared during the run and is left untouched; this run's output is in " + partial_);
  }
  // Swap the old folder out atomically, then remove it (it holds our marker).
  if (::renameat2(AT_FDCWD, partial_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    open_ = false;
    fs::remove_all(partial_, ec);  // now the old output
    return;
  }
  // A file system without RENAME_EXCHANGE: move the old aside first.
  const std::string old = temp_name_beside(target_, "old");
  if (std::rename(target_.c_str(), old.c_str()) != 0) throw OutputError(os_error(target_, "cannot move the old output aside"));
  if (std::rename(partial_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    std::rename(old.c_str(), target_.c_str());
    errno = err;
    throw OutputError(os_error(target_, "cannot move the output into place"));
  }
  open_ = false;
  fs::remove_all(old, ec);
}

BatchDir::BatchDir(const std::string& option, const std::string& path, bool resume, bool overwrite)
    : path_([&] {
        std::string p = checked_output_path(option, path);
        std::error_code ec;
        fs::file_status st = fs::symlink_status(p, ec);
        if (fs::exists(st) && !fs::is_directory(st)) {
          throw InputError(option + ": " + path + " is an existing file, not a folder");
        }
        if (fs::is_directory(st) && !fs::is_empty(p, ec)) {
          if (!has_marker(p, OutputKind::kBatch)) {
            throw InputError(option + ": " + path + " was not written by hphs-sim as a batch (no " + kMarkerName +
                             " marker inside); it is left untouched");
          }
          if (!resume && !overwrite) {
            throw InputError(option + ": " + path +
                             " holds an earlier batch; --resume to finish it, or --overwrite to run every seed again");
          }
        }
        fs::create_directories(p, ec);
        if (ec) throw InputError(option + ": " + path + ": cannot create folder: " + ec.message());
        return p;
      }()),
      lock_(option, path_) {
  if (!has_marker(path_, OutputKind::kBatch)) {
    write_file_atomic((fs::path(path_) / kMarkerName).string(), marker_text(OutputKind::kBatch));
  }
}

bool is_folder_name(const std::string& name) {
  if (name.empty() || name.size() > 100 || name[0] == '.') return false;
  return name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") ==
         std::string::npos;
}

void check_output_file(const std::string& option, const std::string& path, bool overwrite) {
  if (path.empty()) throw InputError(option + ": the path is empty");
  std::error_code ec;
  fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) throw InputError(option + ": " + path + " is a folder; give a file name");
  if (fs::exists(st) && !overwrite) {
    throw InputError(option + ": " + path + " already exists; give a new name, or --overwrite to replace it");
  }
  fs::path parent = fs::absolute(fs::path(path), ec).parent_path();
  if (!fs::is_directory(parent, ec)) throw InputError(option + ": " + parent.string() + ": no such folder");
}

}  // namespace hphs
