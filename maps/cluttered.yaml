# Cluttered field: 27 mixed boxes (0.8-1.2 m sides, any yaw) and cylinders (0.3-0.5 m radius) on a
# staggered lattice, columns 4 m apart at x = 4..24, centres 4 m apart within a column (alternate
# columns shifted by 2 m). The largest footprint reaches 0.85 m from its centre, so every gap between
# neighbours is >= 2.3 m: corridors for the 0.85 m wide robot exist everywhere, but the straight line
# start -> goal is blocked at x = 8, 16 and 24. Start and goal are 30 m apart.
# (Written once by a deterministic Python snippet, random.Random(7); edit by hand from now on.)
name: cluttered
bounds: {x_min_m: -5, x_max_m: 35, y_min_m: -12, y_max_m: 12}
origin: {latitude_deg: 52.2297, longitude_deg: 21.0122, height_m: 100}
start: {x_m: 0, y_m: 0, yaw_deg: 0}
goal: {x_m: 30, y_m: 0}
obstacles:
  - {type: box, name: box0, x_m: 4, y_m: -6, length_m: 0.86, width_m: 1.06, yaw_deg: 0, height_m: 1.03}
  - {type: cylinder, name: cyl1, x_m: 4, y_m: -2, radius_m: 0.32, height_m: 1.37}
  - {type: box, name: box2, x_m: 4, y_m: 2, length_m: 1.16, width_m: 0.89, yaw_deg: 0, height_m: 1.21}
  - {type: cylinder, name: cyl3, x_m: 4, y_m: 6, radius_m: 0.31, height_m: 1.1}
  - {type: box, name: box4, x_m: 8, y_m: -8, length_m: 0.97, width_m: 1.13, yaw_deg: 0, height_m: 0.86}
  - {type: cylinder, name: cyl5, x_m: 8, y_m: -4, radius_m: 0.43, height_m: 1.46}
  - {type: box, name: box6, x_m: 8, y_m: 0, length_m: 0.82, width_m: 1.03, yaw_deg: 0, height_m: 1.21}
  - {type: cylinder, name: cyl7, x_m: 8, y_m: 4, radius_m: 0.31, height_m: 1.48}
  - {type: box, name: box8, x_m: 8, y_m: 8, length_m: 0.92, width_m: 0.86, yaw_deg: 0, height_m: 1.4}
  - {type: cylinder, name: cyl9, x_m: 12, y_m: -6, radius_m: 0.41, height_m: 1.2}
  - {type: box, name: box10, x_m: 12, y_m: -2, length_m: 0.84, width_m: 1.03, yaw_deg: 15, height_m: 1.28}
  - {type: cylinder, name: cyl11, x_m: 12, y_m: 2, radius_m: 0.41, height_m: 1.06}
  - {type: box, name: box12, x_m: 12, y_m: 6, length_m: 0.82, width_m: 0.88, yaw_deg: 45, height_m: 0.84}
  - {type: cylinder, name: cyl13, x_m: 16, y_m: -8, radius_m: 0.39, height_m: 1.34}
  - {type: box, name: box14, x_m: 16, y_m: -4, length_m: 0.94, width_m: 0.9, yaw_deg: 15, height_m: 1.45}
  - {type: cylinder, name: cyl15, x_m: 16, y_m: 0, radius_m: 0.35, height_m: 1.29}
  - {type: box, name: box16, x_m: 16, y_m: 4, length_m: 1.01, width_m: 1.15, yaw_deg: 45, height_m: 1.2}
  - {type: cylinder, name: cyl17, x_m: 16, y_m: 8, radius_m: 0.5, height_m: 1.0}
  - {type: box, name: box18, x_m: 20, y_m: -6, length_m: 0.97, width_m: 1.1, yaw_deg: 15, height_m: 0.88}
  - {type: cylinder, name: cyl19, x_m: 20, y_m: -2, radius_m: 0.38, height_m: 1.45}
  - {type: box, name: box20, x_m: 20, y_m: 2, length_m: 0.83, width_m: 1.02, yaw_deg: 30, height_m: 1.47}
  - {type: cylinder, name: cyl21, x_m: 20, y_m: 6, radius_m: 0.37, height_m: 1.04}
  - {type: box, name: box22, x_m: 24, y_m: -8, length_m: 1.12, width_m: 0.83, yaw_deg: 0, height_m: 1.15}
  - {type: cylinder, name: cyl23, x_m: 24, y_m: -4, radius_m: 0.39, height_m: 1.46}
  - {type: box, name: box24, x_m: 24, y_m: 0, length_m: 0.82, width_m: 1.08, yaw_deg: 45, height_m: 1.26}
  - {type: cylinder, name: cyl25, x_m: 24, y_m: 4, radius_m: 0.38, height_m: 1.0}
  - {type: box, name: box26, x_m: 24, y_m: 8, length_m: 0.81, width_m: 0.98, yaw_deg: 15, height_m: 1.27}
