# CI regression limits, made by scripts/make_regression.py from results/paper/summary.csv
# (seeds 1 and 2): completion_floor = lowest completion - 0.005,
# distance_ceiling_m = 1.15 x mean distance. Checked by tests/regression.sh.
margin_note: 'floor: min completion - 0.005; ceiling: 1.15 x mean distance'
source: results/paper
limits:
  maze:
    hphs: {completion_floor: 0.9918, distance_ceiling_m: 150.8}
    frontier: {completion_floor: 0.9917, distance_ceiling_m: 145.9}
  office:
    hphs: {completion_floor: 0.9901, distance_ceiling_m: 209.0}
    frontier: {completion_floor: 0.9911, distance_ceiling_m: 195.4}
  indoor_1:
    hphs: {completion_floor: 0.9917, distance_ceiling_m: 292.9}
    frontier: {completion_floor: 0.9926, distance_ceiling_m: 386.0}
  indoor_2:
    hphs: {completion_floor: 0.9901, distance_ceiling_m: 348.7}
    frontier: {completion_floor: 0.9899, distance_ceiling_m: 369.9}
