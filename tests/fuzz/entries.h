// One entry per loader, shared by the libFuzzer targets (fuzz_main.cc,
// scripts/fuzz.sh) and the corpus replay test (corpus_test.cc). Each
// writes the input where the loader expects a file, loads it, and lets a
// loaded scene build its physics and ground truth. An InputError is the
// expected answer to bad input; anything else escaping is a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hphs::fuzz {

using Entry = void (*)(const uint8_t* data, size_t size);

struct Target {
  const char* name;  // also the corpus folder under tests/fuzz/corpus/
  Entry entry;
};

const std::vector<Target>& targets();

// Runs one target on one input; returns false for an InputError.
bool run(const Target& t, const std::string& input);

}  // namespace hphs::fuzz
