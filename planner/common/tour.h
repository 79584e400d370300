// Open tours over a distance matrix: start at node 0, visit every node
// once, optionally end at a fixed node. Nearest neighbour builds one;
// 2-opt (reverse a stretch) and Or-opt (move a run of 1 to 3 nodes) then
// improve it until no move shortens it. Neither move ever lengthens a tour.
// Used by the oracle's viewpoint tour and TARE's global and local tours.
#pragma once

#include <vector>

namespace hphs {

using DistanceMatrix = std::vector<std::vector<double>>;

double tour_length(const std::vector<int>& order, const DistanceMatrix& d);

// order[0] (and order.back() when fixed_end) stay in place.
void improve_two_opt(std::vector<int>* order, const DistanceMatrix& d, bool fixed_end);
void improve_or_opt(std::vector<int>* order, const DistanceMatrix& d, bool fixed_end);

// Nearest neighbour from node 0, then 2-opt and Or-opt alternately until
// neither improves. end >= 0 pins the last node.
std::vector<int> plan_tour(const DistanceMatrix& d, int end = -1);

}  // namespace hphs
