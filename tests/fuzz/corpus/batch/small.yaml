name: small
scenes: [scene.yaml]
planners:
  - {name: hphs, configs: [planner.yaml]}
  - {name: frontier}
seeds: [1, 2, 3]
