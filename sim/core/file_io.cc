#include "sim/core/file_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace hphs {

namespace fs = std::filesystem;

std::string os_error(const std::string& path, const std::string& what) {
  return path + ": " + what + ": " + std::strerror(errno);
}

std::string temp_name_beside(const std::string& path, const std::string& tag, const std::string& ext) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(path);
  std::string name = "." + p.filename().string() + "." + tag + "-" + std::to_string(getpid()) + "-" +
                     std::to_string(counter++) + ext;
  return (p.parent_path() / name).string();
}

void write_file_atomic(const std::string& path, std::string_view data) {
  const std::string tmp = temp_name_beside(path, "tmp");
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw OutputError(os_error(path, "cannot create"));
  auto fail = [&](const std::string& what) {
    const int saved = errno;
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    errno = saved;
    throw OutputError(os_error(path, what));
  };
  const char* p = data.data();
  size_t left = data.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write");
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  const int rc = ::close(fd);
  fd = -1;
  if (rc != 0) fail("cannot write");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot move into place");
}

}  // namespace hphs
