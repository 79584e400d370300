// Writing files so that nothing good is ever replaced by something bad.
//
// Every output of hphs-sim goes through write_file_atomic(): the bytes go
// to a temporary name beside the target, each write(2) and the close(2) are
// checked (a full disk shows up at one of them), and only then is the file
// renamed over the target. A failure removes the temporary file and throws
// OutputError naming the target and the operating system's reason, so the
// target is either the old file, untouched, or the whole new one.
#pragma once

#include <string>
#include <string_view>

#include "sim/core/errors.h"

namespace hphs {

// Writes `data` to `path` atomically (see above). The folder must exist.
void write_file_atomic(const std::string& path, std::string_view data);

// "path: what: strerror(errno)" for the current errno.
std::string os_error(const std::string& path, const std::string& what);

// A unique temporary name beside `path` (same folder, so a rename is
// atomic): ".<name>.<tag>-<pid>-<n><ext>", keeping the extension `ext`
// when given (encoders that pick a container by extension need it).
std::string temp_name_beside(const std::string& path, const std::string& tag, const std::string& ext = "");

}  // namespace hphs
