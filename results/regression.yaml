# CI regression limits, made by scripts/make_regression.py from results/paper/summary.csv
# (seeds 1 and 2): completion_floor = lowest completion - 0.005,
# distance_ceiling_m = 1.15 x mean distance. Checked by tests/regression.sh.
margin_note: 'floor: min completion - 0.005; ceiling: 1.15 x mean distance'
source: results/paper
# check compares only these seeds' runs, so it reads a 10-seed reproduction like with like
seeds: [1, 2]
limits:
  maze:
    hphs: {completion_floor: 0.9919, distance_ceiling_m: 172.3}
    hphs_tour: {completion_floor: 0.9922, distance_ceiling_m: 141.0}
    frontier: {completion_floor: 0.9924, distance_ceiling_m: 147.8}
    tdle: {completion_floor: 0.9918, distance_ceiling_m: 262.7}
    tare: {completion_floor: 0.9919, distance_ceiling_m: 245.3}
    oracle: {completion_floor: 0.9920, distance_ceiling_m: 128.3}
  office:
    hphs: {completion_floor: 0.9893, distance_ceiling_m: 204.5}
    hphs_tour: {completion_floor: 0.9888, distance_ceiling_m: 165.4}
    frontier: {completion_floor: 0.9911, distance_ceiling_m: 197.1}
    tdle: {completion_floor: 0.9903, distance_ceiling_m: 314.2}
    tare: {completion_floor: 0.9918, distance_ceiling_m: 231.8}
    oracle: {completion_floor: 0.9896, distance_ceiling_m: 161.3}
  indoor_1:
    hphs: {completion_floor: 0.9910, distance_ceiling_m: 289.5}
    hphs_tour: {completion_floor: 0.9919, distance_ceiling_m: 344.5}
    frontier: {completion_floor: 0.9923, distance_ceiling_m: 386.2}
    tdle: {completion_floor: 0.9910, distance_ceiling_m: 720.5}
    tare: {completion_floor: 0.9926, distance_ceiling_m: 534.8}
    oracle: {completion_floor: 0.9900, distance_ceiling_m: 192.3}
  indoor_2:
    hphs: {completion_floor: 0.9896, distance_ceiling_m: 316.1}
    hphs_tour: {completion_floor: 0.9900, distance_ceiling_m: 293.9}
    frontier: {completion_floor: 0.9900, distance_ceiling_m: 376.3}
    tdle: {completion_floor: 0.9891, distance_ceiling_m: 604.8}
    tare: {completion_floor: 0.9904, distance_ceiling_m: 406.4}
    oracle: {completion_floor: 0.9867, distance_ceiling_m: 182.3}
