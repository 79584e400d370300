# The paper's experiment: the four scenes x every planner x 10 seeds
# (Table 1 and 2 report 10 runs per scene and method), plus the omniscient
# oracle as the reference distance. Paths are relative to this file.
#   hphs-sim batch configs/paper.yaml [--jobs N] [--resume]
name: paper
scenes: [../worlds/maze.yaml, ../worlds/office.yaml, ../worlds/indoor_1.yaml, ../worlds/indoor_2.yaml]
planners:
  - {name: hphs, configs: [hphs.yaml]}
  - {name: hphs, label: hphs_tour, configs: [hphs.yaml, hphs_tour.yaml]}  # a variant, see hphs_tour.yaml
  - {name: frontier}
  - {name: tdle, configs: [tdle.yaml]}
  - {name: tare, configs: [tare.yaml]}
  - {name: oracle, configs: [oracle.yaml]}
seeds: {first: 1, count: 10}
