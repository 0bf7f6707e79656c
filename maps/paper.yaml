# The study's test scenario (spec/docs/choices.md#scenario; the paper only says "four obstacles (cuboids/cylinders)
# between start and goal", so the layout below is derived, not published).
# Start (0, 0) heading east, goal (25.5, 0): D = 25.5 m as inferred from the paper's E/T indices.
# Four obstacles staggered about the straight line (two boxes ~1 x 1-2 m, two cylinders 0.7-0.9 m in
# diameter, ~1 m tall). Each one reaches across y = 0 by more than half the robot width (0.425 m), so the
# straight line is blocked and the robot must weave: right of b1, left of c1, right of b2, left of c2.
# The gap between the 2nd and 3rd obstacles (c1 surface to b2's nearest corner) is ~2.45 m.
# Layout revision: the obstacles alternate farther from the line (b1, b2 near edges at y = +0.3,
# c1, c2 near edges at y = -0.4; was +-0.1..0.4 with the near edges across the line), so that after
# each swerve the robot meets the next obstacle from its own side and threads the gaps, instead
# of one 2-3 m offset clearing all four on the right (c1, c2 now reach down to y = -1.4 / -1.2).
# Every promise above still holds (test_world_io.cpp: offsets 0.5-1.5 m, near edges within the
# robot's half width 0.425 m of the line, the 2-2.5 m gap).
#
# Schema (see libibis/world/src/world_io.cpp for the full description; unknown keys are errors):
#   name, bounds {x_min_m, x_max_m, y_min_m, y_max_m}, ground_z_m (optional, default 0),
#   origin {latitude_deg, longitude_deg, height_m} (WGS-84 of (0, 0, ground)),
#   start {x_m, y_m, yaw_deg}, goal {x_m, y_m},
#   obstacles: list of
#     {type: box,      name, x_m, y_m, length_m, width_m, yaw_deg, height_m, z_min_m (>= 0, default 0)}
#     {type: cylinder, name, x_m, y_m, radius_m, height_m, z_min_m (>= 0, default 0)}
#     {type: hole,     name, x_m, y_m, length_m, width_m, yaw_deg, depth_m}
#     {type: overhang, name, x_m, y_m, length_m, width_m, yaw_deg, z_min_m (> 0, required), height_m}
#   length_m is along the obstacle's own x axis (yaw_deg from W's x), width_m along its y.
#   Names default to "<type><index>" and must be unique.
name: paper
bounds: {x_min_m: -5, x_max_m: 31, y_min_m: -10, y_max_m: 10}
ground_z_m: 0.0
origin: {latitude_deg: 52.2297, longitude_deg: 21.0122, height_m: 100}   # PIAP, Warsaw
start: {x_m: 0, y_m: 0, yaw_deg: 0}
goal: {x_m: 25.5, y_m: 0}
obstacles:
  # y in [0.3, 2.1]: pass on the right (y < -0.13)
  - {type: box, name: b1, x_m: 5.0, y_m: 1.2, length_m: 1.2, width_m: 1.8, yaw_deg: 0, height_m: 1.0}
  # y in [-1.4, -0.4]: pass on the left (y > 0.03)
  - {type: cylinder, name: c1, x_m: 10.5, y_m: -0.9, radius_m: 0.5, height_m: 1.2}
  # x in [13.2, 14.2], y in [0.3, 1.7]: pass on the right (y < -0.13); 2.45 m from c1
  - {type: box, name: b2, x_m: 13.7, y_m: 1.0, length_m: 1.0, width_m: 1.4, yaw_deg: 0, height_m: 1.0}
  # y in [-1.2, -0.4]: pass on the left (y > 0.03)
  - {type: cylinder, name: c2, x_m: 19.5, y_m: -0.8, radius_m: 0.4, height_m: 1.0}
