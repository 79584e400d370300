# --planner hphs: every parameter of the HPHS planner, with its unit, the
# paper's symbol and equation, and where the value comes from: [paper] the
# paper's text, [code] the authors' published implementation (see
# ../shared/paper/reference-implementation.md), [ours] this project's choice
# where neither gives one. Use with:  hphs-sim run --planner hphs --config configs/hphs.yaml
# Keys written as comments are derived from the sensor and E, the effective
# mapping range min(mapper.mapping_range_m, lidar.max_range_m) (10 m for the
# paper's robot), unless set; the value shown is the paper robot's (see
# configs/default.yaml, app/derived_params.h).

hphs:
  lidar_sampling: true          # ablation: LiDAR frontier sampling (Sec. III-A-1) on/off
  image_sampling: true          # ablation: local image frontier sampling (Sec. III-A-2) on/off;
                                #   the global search of the termination test stays on
  subregions: true              # ablation: off = one global region (no arrangement)
  path_distances: true          # Eq. 4's first leg and Eq. 5 by path distance through the known free
                                #   space (a Dijkstra on a coarse copy of the costmap); false: Euclidean
                                #   as the paper [ours, as the published code's notes suggest]
  path_cell_factor: 3           # coarse cell of that field, in map cells (0.3 m) [ours]
  path_period_s: 0.5            # the field is expanded from the robot this often (s) [ours]

  lidar:                        # Sec. III-A-1, Eq. 1-2
    slice_half_height_m: 0.2    # the slice at height z: points within this of the sensor height (m) [code]
    # min_range_m: 0.2          # derived = 2 lidar.min_range_m; paper robot: 0.2
                                #   planar range kept (m) [code]
    # max_range_m: 10.0         # derived = E (range cap; open-sector points lie here); paper robot: 10.0
                                #   empty bins count as this range; open-sector points lie here (m) [code]
    # bins: 360                 # derived = min(360, lidar.columns) (no bin without a column); paper robot: 360
                                #   polar-angle bins of 1 deg over the full circle; the last neighbours the first,
                                #   so the pair across -180 deg is compared too. The code's 361 bins over
                                #   -180..180 with azimuths -180..179 leave bin 360 always at the maximum
                                #   range (a closed 3 m circle gave a gap frontier at 179.5 deg) [ours; code 361]
    # r_gap_m: 1.2              # derived = 0.12 E; paper robot: 1.2
                                #   r_gap, Eq. 1: range jump between neighbouring bins (m) [code]
    # theta_inf_bins: 15        # derived = max(1, round(15 deg in bins)); paper robot: 15
                                #   theta_inf, Eq. 2: empty run length (bins = deg) [code]
    open_sector_half_fov_deg: 90.0  # open sectors only within +-this of the heading (deg) [code]
    surface_tolerance_m: 0.1    # a jump whose far return lies within this of the line through the near
                                #   return and its other neighbour is one wall seen at a grazing angle,
                                #   not an occlusion: no gap frontier (the paper: a gap is "a corridor
                                #   passage or slightly larger occlusions"). 20 seeds: office 177.0 ->
                                #   166.7 m, indoor 1 272.5 -> 260.2 m, maze and indoor 2 within 2 m;
                                #   0 = off, as the code (m) [ours]

  image:                        # Sec. III-A-2
    # window_half_m: 4.0        # derived = min(4 m, E) (d_s); paper robot: 4.0
                                #   d_s: local map window +-d_s around the robot (m) [code]
    global_window_half_m: 50.0  # termination: one global search in +-this when no frontier is left (m) [code]
    obstacle_grow_px: 5         # obstacle contours drawn this thick before removing their edges (px) [code]

  filter:                       # Sec. III-B
    window_half_m: 0.3          # validity window around a new point (m) [code]
    min_unknown_fraction: 0.2   # its unknown fraction must lie in (min, max) [code]
    max_unknown_fraction: 0.9   #   ("rejects points that belong to the known region") [code]
    max_occupied_fraction: 0.3  # occupied fraction below this [code]
    obstacle_clearance_m: 0.1   # no occupied cell within +-this ("near obstacles") (m) [code]
    dedup_gap_m: 0.3            # duplicates of its own kind within (m): gap frontiers [code]
    # dedup_open_sector_m: 2.0  # derived = 0.2 E; paper robot: 2.0
                                #   open-sector frontiers [code]
    dedup_image_m: 0.5          #   image frontiers; these per-kind memories are never pruned [code]
    # dedup_any_m: 1.5          # derived = 0.15 E; paper robot: 1.5
                                #   duplicate of any current frontier within this (m) [code]
    # fov_radius_m: 2.5         # derived = 0.25 E; paper robot: 2.5
                                #   field-of-view test: dropped if a current frontier is in line of sight
                                #   within this (m) [paper; radius ours]
    fov_sensor_model: true      # that sight line as the LiDAR sees: through free cells only (unknown hides as
                                #   an obstacle does; the two points' own cells excepted); false: only
                                #   occupied cells block, which let points behind unknown space shadow each
                                #   other. Seeds 1-3 (with drop_unreachable on): indoor 1 348.4 m against
                                #   305.9 m with false, indoor 2 300.3 against 289.4 m; kept as the paper's
                                #   test, the spread between seeds is larger [paper; ours]
    fov_min_range_m: 0.0        # nearer than this the sight test does not apply (the LiDAR's vertical field
                                #   of view leaves no blind ring at the band's height: 0) (m) [ours]
    # visited_radius_m: 1.5     # derived = 0.15 E; paper robot: 1.5
                                #   visited: every frontier is removed when the robot comes this close, as the
                                #   paper's filter "deletes frontier points that the robot has visited" (m);
                                #   the code's 2.0 drops frontiers the robot only passed by (indoor 2: 339 m
                                #   mean over seeds 1-3 against 284 m with 0, before the phantom rule);
                                #   1.5 as the goal's radius. Seeds 1-3: indoor 1 348.4 m against 359.3 m
                                #   with 0, indoor 2 300.3 against 319.8 m [paper; code 2.0]
    # visited_goal_radius_m: 1.5 # derived = 0.15 E; paper robot: 1.5
                                #   the current goal is removed this close: visited [paper, code 1.5 m]
    # min_sample_distance_m: 2.0 # derived = 0.2 E; paper robot: 2.0
                                #   new points closer than this to the robot are not added: taken as goals
                                #   they were visited at once and sampled again, flipping the target
                                #   every cycle (m) [ours]
    # recheck_half_m: 0.6       # derived = 2 robot.radius_m; paper robot: 0.6
                                #   each cycle, removed if this window (m) holds [code]
    # recheck_max_occupied: 5   # derived = max(1, round(5 recheck_half_m / 0.6 m)); paper robot: 5
                                #   at least this many occupied cells (a wall's line across it) [code]
    recheck_min_unknown: 1      #   or at most this many unknown cells [code]
    unreachable_radius_m: 0.5   # unreachable (reported by navigation): removed, and nothing is sampled
                                #   again this close (m) [paper; radius ours]
    drop_unreachable: false     # paper: unreachable frontiers are deleted "in real time": true removes, each
                                #   cycle, one the path field (expanded after it was sampled) does not reach
                                #   while some frontier is reachable. Off: it sits the cycle out, and
                                #   navigation's failure on it as a goal removes it. The coarse field does not
                                #   reach gap points behind occlusions (their very purpose) nor narrow doors:
                                #   seeds 1-3, indoor 1 348.4 m with it against 266.3 m without, indoor 2
                                #   300.3 against 321.5 m [ours; paper true]
    # revisit_radius_m: 1.5     # derived = 0.15 E; paper robot: 1.5
                                #   the termination searches take no point this close to a goal already
                                #   removed as visited: the robot stood by it and what is left there
                                #   cannot be seen (indoor 2, 10 seeds: 287.6 -> 278.0 m); also to a
                                #   termination search's goal that settled with the robot within twice
                                #   visited_goal_radius_m of it (a wall that steep rays mark and grazing
                                #   ones from afar clear: a TurtleBot3 Burger shuttled 950 m after 99 % on
                                #   indoor 2 seed 3, 725 m in all with the mark). Marking every settled
                                #   goal, the robot still far off, hid real frontiers (soak rooms 140 and
                                #   hazards 36 ended at 80.2 / 89.0 %, the TurtleBot2's maze 148 at
                                #   58.0 %); 0 = off (m) [ours]
    revisit_failed_searches: false # true: a termination search's find that navigation found unreachable,
                                #   or reached without clearing it, counts as visited, so the searches take
                                #   no point within revisit_radius_m of it (the rest of one sliver or pocket)
                                #   instead of only unreachable_radius_m. Measured, HPHS, seeds 1-20: maze
                                #   and office unchanged, indoor 1 261.8 -> 259.3 m, indoor 2 322.9 -> 312.8 m
                                #   (worst seed 430 -> 403 m, the fountain's sliver; HPHS / oracle at most
                                #   2.94 -> 2.75, above 2.0 on 12 -> 11 seeds), completion unchanged;
                                #   on soak worlds 1-90 mazes and rooms unchanged, hazards 161.6 -> 138.8 m
                                #   but 2 of 30 end below 0.99 (w6 98.5 %, w9 96.8 %: the looks into a slit's
                                #   room need the neighbouring finds it gives up). Off [ours]

  subregion:                    # Sec. III-C, Eq. 3-4
    initial_cells: 3            # n_w = n_h at the start [code]
    max_cell_size_m: 10.0       # a side longer than this adds a row or column, one per cycle (m) [code] (not derived: the subregions order the map, not the view)
    lambda1: 0.1                # lambda_1, Eq. 3: distance decay (1/m) [code]
    lambda2: 0.3                # lambda_2, Eq. 3: DTW weight; 0 = DTW off (1/m) [code]
    lambda3: 3.0                # lambda_3, Eq. 4: weight of the robot-to-first-centre leg [code]
    exact_count: 5              # K: the K nearest subregions are ordered over all K! orders; the rest
                                #   follow by nearest neighbour [code for K; heuristic ours]
    distance: euclidean         # E in Eq. 4: centre-to-centre Euclidean distance [paper]
    tour: false                 # true: order the subregions by the shortest open tour from the robot
                                #   (nearest neighbour, 2-opt, Or-opt; first leg as above, no DTW) instead
                                #   of Eq. 3, whose decaying sum leaves far remnants for last. A variant,
                                #   not the paper's method: configs/hphs_tour.yaml, "hphs_tour" in the
                                #   paper batch [ours]

  selection:                    # Sec. III-D, Eq. 5-8; min-max normalisation over the candidates [paper]
    tau1: 0.8                   # tau_1: travelling gain weight, Euclidean distance, Eq. 5 [code weight]
    tau2: 0.1                   # tau_2: orientation gain weight, Eq. 6 [code weight]
    tau3: 0.1                   # tau_3: information gain weight, Eq. 7 [code weight]
    # kernel_m: 4.0             # derived = min(4 m, E) (k); paper robot: 4.0
                                #   k: side of the k x k information kernel (m) [code]
    s_occupied: 1.0             # s_o, Eq. 7: cell scores with 0 <= s_o <= s_f <= s_u [paper; values
    s_free: 3.0                 # s_f      mirror the code's 5 / 3 / 1 costs]
    s_unknown: 5.0              # s_u
    switch_margin: 0.1          # the current goal is kept unless a new best beats its Gain by this;
                                #   0 = pure argmax every cycle (Algorithm 1) [ours]
    # min_commit_s: 1.0         # derived = 0.2 E / robot.max_speed_mps; paper robot: 1.0
                                #   a goal that still stands is kept this long before another may replace
                                #   it, so the target cannot flip between subregions every cycle; 10 seeds:
                                #   indoor 1 297.5 m mean (0 s: 309.5 m with a 571 m livelock run;
                                #   3 s: 291 m, but maze and office 8 to 26 % longer) (s) [ours]
    # dense_check_min_cells: 10 # derived = round(max(0.7 m, 0.1 E) / mapper.resolution_m); paper robot: 10
                                #   before declaring completion, a dense frontier detection over the map:
                                #   a group of at least this many cells reachable through the known free
                                #   space keeps the exploration going (the published filter drops
                                #   corridor-turn and doorway frontiers; without this 18 % of 200
                                #   generated worlds ended below 95 %); 0 = Algorithm 1 as published [ours]
                                #   (when the path field reaches no group, the nearest in a straight line,
                                #   and navigation decides). A 3.5 m sensor sees a door's far side only
                                #   as the sparse edge at its range cap: at 10 for every robot a
                                #   TurtleBot3 Burger was declared done at 73 % of a generated hazards
                                #   world, the room behind two doors unseen (98.3 % with 7; with 5 the
                                #   paper scenes cost it +50 % distance) [ours]
    dense_check_open_edges: true # the check also counts a group of dense_check_min_cells open edge cells:
                                #   Yamauchi's frontier cells (a free 4-neighbour), which keep whole the sparse
                                #   edge a 3.5 m sensor maps at its range cap, with no occupied neighbour (range
                                #   noise flips cells inside walls, not in the open), where the unknown reaches
                                #   the map window's edge (not a pocket the map encloses). TurtleBot3 Burger,
                                #   generated rooms worlds 110 / 62 / 5 / 38: declared done at 4.3 / 6.8 / 34.1 /
                                #   50.9 %, with it 99.5 / 99.4 / 99.5 / 99.1 %; paper scenes, 10 seeds: 7 of 80
                                #   hphs runs move, by +1.6 m at most (planner/common/frontier_cells.h) [ours]
    # dense_passage_min_cells: 4 # derived = floor(lethal_radius_m / mapper.resolution_m) + 1; paper robot: 4
                                #   the check also counts a group of at least this many cells that closes a
                                #   passage made for the robot, and exempts it from the revisit rule: a
                                #   standable free cell near it, walled in square to the way to it (walls at
                                #   most 2 lethal + 0.4 m apart) along 2 lethal / cell cells behind, half of
                                #   them by two mapped walls; unknown cells past it; a mouth the robot's
                                #   centre passes; an unknown side of at least a disc of radius E / 2 (a
                                #   solid obstacle's inside is smaller). A corridor's mapped end is round
                                #   and shows fewer cells than the corridor is wide: TurtleBot3 Burger,
                                #   generated hazards world 135, 4 cells of a 0.45 m corridor, done at
                                #   74.9 % (99.8 % with it); a TurtleBot2 came within the visited radius of
                                #   a corridor's mouth on world 69 (67.3 -> 99.4 %). Paper scenes, 10 seeds:
                                #   no HPHS run moves. Rejected: any group beside a standable cell (28 of
                                #   40 paper HPHS runs longer, indoor 2 seed 1 295 -> 513 m: holes in
                                #   pillars' and walls' outlines); walls beside the standable cell only (6
                                #   moved, indoor 1 seed 9 237 -> 354 m, a hole in the building's corner);
                                #   one wall and unknown on every cross-section (hphs_tour indoor 1 seed 7
                                #   258 -> 414 m, a corner's narrowing tip); 0 = off [ours]
    # dense_group_radius_cells: 3 # derived = max(1, round(0.3 m / mapper.resolution_m)); paper robot: 3
                                #   that check's frontier cells within this many cells (Chebyshev) form one
                                #   group; the baselines' 2 split the sparse cells of an edge seen only at
                                #   the range cap (a corridor's far end 10 m away) into groups of 9 and 5,
                                #   and a generated maze was declared done at 88 % (99.8 % with 3). Paper
                                #   scenes, 10 seeds: maze and indoor 2 unchanged, office -0.9 %, indoor 1
                                #   +2.1 %. Rejected: one free neighbour instead of three (+20 to +68 %),
                                #   5 cells a group (+1 to +29 %) [ours]
    done_confirm_cycles: 10     # completion is declared after this many cycles in a row without a
                                #   frontier (1 s): the first scans can leave none (6 of 200 soak worlds
                                #   ended at 4 to 51 %, the robot still in its start room); 1 = at once,
                                #   as Algorithm 1 [ours, as the frontier baseline]
    give_up_after_s: 60.0         # done once every goal for this long (100 at least) was unreachable, none reached
                                #   between (planner/common/goal_tracker.h); 0: never [ours, every planner]
    look_at_unreachable: true   # before declaring completion, each goal navigation could not reach is
                                #   looked at once from a view point within 0.95 E of it (what lies behind a
                                #   slit narrower than the robot is observable); the goal whose view point
                                #   navigation reaches first goes first [ours]
    look_min_gain_cells: 50     # a look that maps fewer new cells than this is a strike ...
    look_max_strikes: 3         # ... and this many in a row end the looks [ours]
    look_max_distance_m: 1.0e9  # goals farther than this from the robot are not looked at (m): no limit.
                                #   At 0.5 E (5 m, the last round) the looks skipped the room behind a
                                #   slit whenever the robot ended farther from it: 30 generated hazards
                                #   worlds 22 -> 26 runs at >= 99 %, lowest 86.0 -> 98.1 %; the paper's
                                #   scenes +0 to +4 % distance (10 seeds) [ours]
