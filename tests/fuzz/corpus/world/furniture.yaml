name: furniture
start: {x_m: 0, y_m: 0, yaw_rad: 0.3}
primitives:
  - {type: box, name: 'wall', center_m: [3, 0], size_m: [0.15, 4], yaw_rad: 0.2, z_min_m: 0, z_max_m: 2.5}
  - {type: cylinder, center_m: [-3, 0], radius_m: 0.5, z_min_m: 0, z_max_m: 1}
  - {type: polygon, vertices_m: [[0, 2], [2, 2], [1, 2.5], [2, 3], [0, 3]], z_min_m: 0.7, z_max_m: 0.8}
  - {type: chain, vertices_m: [[-5, -5], [5, -5], [5, 5], [-5, 5]], z_min_m: 0, z_max_m: 2}
