# The CI regression batch: every planner, the example Python planner (examples/python, limits from
# results/python), the four scenes, 2 seeds; results/regression.yaml holds the accepted limits.
name: regression
scenes: [../worlds/maze.yaml, ../worlds/office.yaml, ../worlds/indoor_1.yaml, ../worlds/indoor_2.yaml]
planners:
  - {name: hphs, configs: [hphs.yaml]}
  - {name: hphs, label: hphs_tour, configs: [hphs.yaml, hphs_tour.yaml]}
  - {name: frontier}
  - {name: tdle, configs: [tdle.yaml]}
  - {name: tare, configs: [tare.yaml]}
  - {name: oracle, configs: [oracle.yaml]}
  - {name: "py:../examples/python/frontier_planner.py:FrontierPlanner"}
seeds: [1, 2]
