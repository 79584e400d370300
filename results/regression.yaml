# CI regression limits, made by scripts/make_regression.py from results/paper/summary.csv and results/python/summary.csv
# (seeds 1 and 2): completion_floor = lowest completion - 0.005,
# distance_ceiling_m = 1.15 x mean distance. Checked by tests/regression.sh.
margin_note: 'floor: min completion - 0.005; ceiling: 1.15 x mean distance'
source: results/paper + results/python
# check compares only these seeds' runs, so it reads a 10-seed reproduction like with like
seeds: [1, 2]
limits:
  maze:
    hphs: {completion_floor: 0.9931, distance_ceiling_m: 155.5}
    hphs_tour: {completion_floor: 0.9928, distance_ceiling_m: 142.9}
    frontier: {completion_floor: 0.9923, distance_ceiling_m: 139.9}
    tdle: {completion_floor: 0.9928, distance_ceiling_m: 269.0}
    tare: {completion_floor: 0.9925, distance_ceiling_m: 269.7}
    oracle: {completion_floor: 0.9850, distance_ceiling_m: 120.3}
    py_frontier: {completion_floor: 0.9920, distance_ceiling_m: 158.6}
  office:
    hphs: {completion_floor: 0.9901, distance_ceiling_m: 194.4}
    hphs_tour: {completion_floor: 0.9890, distance_ceiling_m: 168.8}
    frontier: {completion_floor: 0.9904, distance_ceiling_m: 153.9}
    tdle: {completion_floor: 0.9908, distance_ceiling_m: 283.4}
    tare: {completion_floor: 0.9923, distance_ceiling_m: 244.4}
    oracle: {completion_floor: 0.9850, distance_ceiling_m: 149.8}
    py_frontier: {completion_floor: 0.9921, distance_ceiling_m: 214.6}
  indoor_1:
    hphs: {completion_floor: 0.9914, distance_ceiling_m: 381.6}
    hphs_tour: {completion_floor: 0.9921, distance_ceiling_m: 289.5}
    frontier: {completion_floor: 0.9922, distance_ceiling_m: 270.1}
    tdle: {completion_floor: 0.9927, distance_ceiling_m: 644.8}
    tare: {completion_floor: 0.9929, distance_ceiling_m: 317.7}
    oracle: {completion_floor: 0.9851, distance_ceiling_m: 177.2}
    py_frontier: {completion_floor: 0.9929, distance_ceiling_m: 301.3}
  indoor_2:
    hphs: {completion_floor: 0.9902, distance_ceiling_m: 323.9}
    hphs_tour: {completion_floor: 0.9905, distance_ceiling_m: 342.1}
    frontier: {completion_floor: 0.9913, distance_ceiling_m: 375.7}
    tdle: {completion_floor: 0.9912, distance_ceiling_m: 539.5}
    tare: {completion_floor: 0.9913, distance_ceiling_m: 401.0}
    oracle: {completion_floor: 0.9850, distance_ceiling_m: 176.2}
    py_frontier: {completion_floor: 0.9904, distance_ceiling_m: 338.6}
