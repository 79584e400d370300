# A variant of HPHS, not the paper's method: the subregions are ordered by
# the shortest open tour from the robot through their centres (the robot's
# leg by path distance) instead of Eq. 3's revenue. Everything else is
# configs/hphs.yaml. Use after it:
#   hphs-sim run --planner hphs --config configs/hphs.yaml --config configs/hphs_tour.yaml
hphs:
  subregion:
    tour: true
