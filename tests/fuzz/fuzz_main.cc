// A libFuzzer target for one loader, chosen at compile time by
// HPHS_FUZZ_TARGET (a name from entries.cc). Built by scripts/fuzz.sh.
#include <cstring>
#include <string>

#include "entries.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const hphs::fuzz::Target* target = [] {
    for (const auto& t : hphs::fuzz::targets()) {
      if (std::strcmp(t.name, HPHS_FUZZ_TARGET) == 0) return &t;
    }
    __builtin_trap();
  }();
  hphs::fuzz::run(*target, std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
