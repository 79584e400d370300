# CI regression limits, made by scripts/make_regression.py from results/paper/summary.csv
# (seeds 1 and 2): completion_floor = lowest completion - 0.005,
# distance_ceiling_m = 1.15 x mean distance. Checked by tests/regression.sh.
margin_note: 'floor: min completion - 0.005; ceiling: 1.15 x mean distance'
source: results/paper
limits:
  maze:
    hphs: {completion_floor: 0.9915, distance_ceiling_m: 152.1}
    frontier: {completion_floor: 0.9917, distance_ceiling_m: 149.1}
  office:
    hphs: {completion_floor: 0.9902, distance_ceiling_m: 183.5}
    frontier: {completion_floor: 0.9907, distance_ceiling_m: 218.2}
  indoor_1:
    hphs: {completion_floor: 0.9921, distance_ceiling_m: 289.1}
    frontier: {completion_floor: 0.9927, distance_ceiling_m: 361.3}
  indoor_2:
    hphs: {completion_floor: 0.9898, distance_ceiling_m: 309.2}
    frontier: {completion_floor: 0.9899, distance_ceiling_m: 363.5}
