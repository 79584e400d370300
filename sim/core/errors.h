// The errors every loader and writer of the project may throw. No yaml-cpp
// here: a header that only reports bad input includes this, not
// sim/core/yaml_reader.h.
#pragma once

#include <stdexcept>

namespace hphs {

// An error in a user's input (file or flag). The message is complete.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file or folder could not be written (full disk, permissions, a
// vanished folder). The message names the path and the OS reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hphs
