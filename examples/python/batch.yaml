# The example Python frontier planner beside the C++ frontier baseline on the
# paper's four scenes, seeds 1 to 3: the table in results/python/ and the
# README's "Python" section. Paths are relative to this file.
#   build/hphs-sim batch examples/python/batch.yaml --jobs 1 --out results/python
# --jobs 1 keeps the two planners' real-time factors comparable (one run at a
# time, the same load for both). A file spec (py:FILE.py:Class) needs no
# PYTHONPATH; the runs are filed under the name the class registers.
name: python
scenes: [../../worlds/maze.yaml, ../../worlds/office.yaml, ../../worlds/indoor_1.yaml, ../../worlds/indoor_2.yaml]
planners:
  - {name: frontier}
  - {name: "py:frontier_planner.py:FrontierPlanner"}
seeds: [1, 2, 3]
