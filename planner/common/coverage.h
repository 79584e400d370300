// Line-of-sight coverage on a raster, and greedy set cover: the pieces the
// oracle and TARE use to choose viewpoints.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace hphs {

// A w x h raster, row-major; blocked cells stop a ray and are seen.
struct SightRaster {
  int width = 0, height = 0;
  std::vector<uint8_t> blocked;
};

// The cells seen from the centre of cell (cx, cy): `rays` rays evenly
// spread, each walked in half-cell steps up to range_cells, ending at the
// first blocked cell (included). Each cell once, in no particular order.
// `stamp` is scratch of raster size, kept between calls.
void visible_cells(const SightRaster& r, int cx, int cy, double range_cells, int rays, std::vector<int>* out,
                   std::vector<uint32_t>* stamp, uint32_t* stamp_id);

// Greedy set cover: sets[i] lists element ids in [0, n_elements). Picks
// the set with the largest number of uncovered elements (ties: the lowest
// index) until no set adds min_gain or target_fraction of the coverable
// elements is covered. top_k > 1 picks uniformly among the k best instead
// (TARE's randomised cover), with rng. Returns the chosen sets in order.
std::vector<int> greedy_cover(const std::vector<std::vector<int>>& sets, int n_elements, int min_gain,
                              double target_fraction, int top_k = 1, std::mt19937_64* rng = nullptr);

}  // namespace hphs
