# U-shaped trap: three boxes form a U that opens towards the start (west), with the goal behind its
# closed end. The interior is 4.0 m wide (y in [-2, 2]) and ~4.2 m deep (x in [7.75, 12]), so a purely
# reactive go-to-goal controller drives into the pocket and stalls against the back wall; reaching the
# goal needs leaving the U and going around an arm (either side, free space |y| > 2.5 m).
name: u_trap
bounds: {x_min_m: -5, x_max_m: 22, y_min_m: -10, y_max_m: 10}
origin: {latitude_deg: 52.2297, longitude_deg: 21.0122, height_m: 100}
start: {x_m: 0, y_m: 0, yaw_deg: 0}
goal: {x_m: 16, y_m: 0}
obstacles:
  # closed end: x in [12, 12.5], y in [-2.5, 2.5]
  - {type: box, name: back_wall, x_m: 12.25, y_m: 0, length_m: 0.5, width_m: 5.0, height_m: 1.2}
  # arms: x in [7.75, 12.25], y in [2, 2.5] and [-2.5, -2]
  - {type: box, name: left_arm, x_m: 10.0, y_m: 2.25, length_m: 4.5, width_m: 0.5, height_m: 1.2}
  - {type: box, name: right_arm, x_m: 10.0, y_m: -2.25, length_m: 4.5, width_m: 0.5, height_m: 1.2}
