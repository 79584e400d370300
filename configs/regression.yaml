# The CI regression batch: HPHS and the frontier baseline, the four
# scenes, 2 seeds; results/regression.yaml holds the accepted limits.
name: regression
scenes: [../worlds/maze.yaml, ../worlds/office.yaml, ../worlds/indoor_1.yaml, ../worlds/indoor_2.yaml]
planners:
  - {name: hphs, configs: [hphs.yaml]}
  - {name: frontier}
seeds: [1, 2]
