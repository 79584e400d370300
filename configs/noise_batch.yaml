# The paper's four scenes with each noise level (configs/noise/), every planner, with and
# without scan matching, seeds 1 to 3. Paths are relative to this file.
#   hphs-sim batch configs/noise_batch.yaml --out results/noise [--jobs N] [--resume]
# A method's label is <planner>_<level> (odometry only) or <planner>_<level>_sm (with scan matching).
name: noise
scenes: [../worlds/maze.yaml, ../worlds/office.yaml, ../worlds/indoor_1.yaml, ../worlds/indoor_2.yaml]
planners:
  - {name: hphs, label: hphs_mild, configs: [hphs.yaml, noise/mild.yaml]}
  - {name: hphs, label: hphs_mild_sm, configs: [hphs.yaml, noise/mild.yaml, noise/scan_matching.yaml]}
  - {name: frontier, label: frontier_mild, configs: [noise/mild.yaml]}
  - {name: frontier, label: frontier_mild_sm, configs: [noise/mild.yaml, noise/scan_matching.yaml]}
  - {name: tdle, label: tdle_mild, configs: [tdle.yaml, noise/mild.yaml]}
  - {name: tdle, label: tdle_mild_sm, configs: [tdle.yaml, noise/mild.yaml, noise/scan_matching.yaml]}
  - {name: tare, label: tare_mild, configs: [tare.yaml, noise/mild.yaml]}
  - {name: tare, label: tare_mild_sm, configs: [tare.yaml, noise/mild.yaml, noise/scan_matching.yaml]}
  - {name: hphs, label: hphs_typical, configs: [hphs.yaml, noise/typical.yaml]}
  - {name: hphs, label: hphs_typical_sm, configs: [hphs.yaml, noise/typical.yaml, noise/scan_matching.yaml]}
  - {name: frontier, label: frontier_typical, configs: [noise/typical.yaml]}
  - {name: frontier, label: frontier_typical_sm, configs: [noise/typical.yaml, noise/scan_matching.yaml]}
  - {name: tdle, label: tdle_typical, configs: [tdle.yaml, noise/typical.yaml]}
  - {name: tdle, label: tdle_typical_sm, configs: [tdle.yaml, noise/typical.yaml, noise/scan_matching.yaml]}
  - {name: tare, label: tare_typical, configs: [tare.yaml, noise/typical.yaml]}
  - {name: tare, label: tare_typical_sm, configs: [tare.yaml, noise/typical.yaml, noise/scan_matching.yaml]}
  - {name: hphs, label: hphs_harsh, configs: [hphs.yaml, noise/harsh.yaml]}
  - {name: hphs, label: hphs_harsh_sm, configs: [hphs.yaml, noise/harsh.yaml, noise/scan_matching.yaml]}
  - {name: frontier, label: frontier_harsh, configs: [noise/harsh.yaml]}
  - {name: frontier, label: frontier_harsh_sm, configs: [noise/harsh.yaml, noise/scan_matching.yaml]}
  - {name: tdle, label: tdle_harsh, configs: [tdle.yaml, noise/harsh.yaml]}
  - {name: tdle, label: tdle_harsh_sm, configs: [tdle.yaml, noise/harsh.yaml, noise/scan_matching.yaml]}
  - {name: tare, label: tare_harsh, configs: [tare.yaml, noise/harsh.yaml]}
  - {name: tare, label: tare_harsh_sm, configs: [tare.yaml, noise/harsh.yaml, noise/scan_matching.yaml]}
seeds: [1, 2, 3]
