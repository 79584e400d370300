// The result map as a PNG in the style of the paper's figures: the final
// occupancy map (free white, occupied black, unknown grey), the scene's
// true outline faintly, the trajectory from red (start) to purple (end),
// and a title line with the run's figures.
#pragma once

#include <string>

#include "app/runner.h"
#include "sim/world.h"

namespace hphs {

void render_map_png(const RunResult& result, const World& world, const std::string& path,
                    double pixels_per_m = 20.0);

}  // namespace hphs
