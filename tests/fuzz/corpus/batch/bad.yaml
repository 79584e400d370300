name: x
scenes: [nothere.yaml]
planners: []
seeds: [a]
