# CI regression limits, made by scripts/make_regression.py from results/paper/summary.csv and results/python/summary.csv
# (seeds 1 and 2): completion_floor = lowest completion - 0.005,
# distance_ceiling_m = 1.15 x mean distance. Checked by tests/regression.sh.
margin_note: 'floor: min completion - 0.005; ceiling: 1.15 x mean distance'
source: results/paper + results/python
# check compares only these seeds' runs, so it reads a 10-seed reproduction like with like
seeds: [1, 2]
limits:
  maze:
    hphs: {completion_floor: 0.9925, distance_ceiling_m: 128.7}
    hphs_tour: {completion_floor: 0.9928, distance_ceiling_m: 142.6}
    frontier: {completion_floor: 0.9923, distance_ceiling_m: 148.8}
    tdle: {completion_floor: 0.9927, distance_ceiling_m: 269.3}
    tare: {completion_floor: 0.9929, distance_ceiling_m: 188.7}
    oracle: {completion_floor: 0.9851, distance_ceiling_m: 117.9}
    py_frontier: {completion_floor: 0.9923, distance_ceiling_m: 156.8}
  office:
    hphs: {completion_floor: 0.9896, distance_ceiling_m: 157.2}
    hphs_tour: {completion_floor: 0.9892, distance_ceiling_m: 186.0}
    frontier: {completion_floor: 0.9904, distance_ceiling_m: 167.8}
    tdle: {completion_floor: 0.9915, distance_ceiling_m: 333.6}
    tare: {completion_floor: 0.9920, distance_ceiling_m: 258.5}
    oracle: {completion_floor: 0.9850, distance_ceiling_m: 145.4}
    py_frontier: {completion_floor: 0.9923, distance_ceiling_m: 208.9}
  indoor_1:
    hphs: {completion_floor: 0.9921, distance_ceiling_m: 324.5}
    hphs_tour: {completion_floor: 0.9913, distance_ceiling_m: 278.5}
    frontier: {completion_floor: 0.9925, distance_ceiling_m: 315.9}
    tdle: {completion_floor: 0.9925, distance_ceiling_m: 610.7}
    tare: {completion_floor: 0.9923, distance_ceiling_m: 435.3}
    oracle: {completion_floor: 0.9851, distance_ceiling_m: 175.7}
    py_frontier: {completion_floor: 0.9926, distance_ceiling_m: 313.0}
  indoor_2:
    hphs: {completion_floor: 0.9899, distance_ceiling_m: 335.7}
    hphs_tour: {completion_floor: 0.9908, distance_ceiling_m: 357.7}
    frontier: {completion_floor: 0.9908, distance_ceiling_m: 415.4}
    tdle: {completion_floor: 0.9913, distance_ceiling_m: 813.7}
    tare: {completion_floor: 0.9912, distance_ceiling_m: 374.2}
    oracle: {completion_floor: 0.9850, distance_ceiling_m: 168.4}
    py_frontier: {completion_floor: 0.9910, distance_ceiling_m: 285.3}
