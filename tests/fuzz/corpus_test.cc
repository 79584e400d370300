// Replays every committed fuzz input (tests/fuzz/corpus/<target>/*) through
// its loader: each must load or be refused with an InputError, never crash
// or throw anything else. Crashes found by scripts/fuzz.sh are added to the
// corpus, so each stays a regression test here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fuzz/entries.h"

namespace hphs::fuzz {
namespace {

namespace fs = std::filesystem;

TEST(FuzzCorpus, EveryInputLoadsOrIsRefusedCleanly) {
  int inputs = 0;
  for (const Target& t : targets()) {
    fs::path dir = fs::path("tests/fuzz/corpus") / t.name;
    ASSERT_TRUE(fs::is_directory(dir)) << dir << ": every target has a seed corpus";
    int here = 0, loaded = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
      std::ifstream in(e.path(), std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      SCOPED_TRACE(e.path().string());
      EXPECT_NO_THROW(loaded += run(t, ss.str()) ? 1 : 0);
      ++here;
    }
    EXPECT_GE(here, 2) << t.name;
    // The seeds include at least one good input, so the loader's happy
    // path stays covered.
    EXPECT_GE(loaded, 1) << t.name;
    inputs += here;
  }
  EXPECT_GT(inputs, 0);
}

}  // namespace
}  // namespace hphs::fuzz
