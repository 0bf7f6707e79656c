# Bad world fixture: a box 1e12 m long (line 8)
name: long
bounds: {x_min_m: -5, x_max_m: 30, y_min_m: -10, y_max_m: 10}
origin: {latitude_deg: 52.2, longitude_deg: 21.0, height_m: 100}
start: {x_m: 0, y_m: 0, yaw_deg: 0}
goal: {x_m: 20, y_m: 0}
obstacles:
  - {type: box, name: wall, x_m: 10, y_m: 5, length_m: 1e12, width_m: 1, height_m: 1}
