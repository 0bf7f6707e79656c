# Bad world fixture: an octal-looking number, 017 (15 in YAML 1.1; line 9)
name: bad
bounds: {x_min_m: -5, x_max_m: 30, y_min_m: -10, y_max_m: 10}
origin: {latitude_deg: 52.2, longitude_deg: 21.0, height_m: 100}
start: {x_m: 0, y_m: 0, yaw_deg: 0}
goal: {x_m: 20, y_m: 0}
obstacles:
  - {type: box, name: b1, x_m: 5, y_m: 0, length_m: 1, width_m: 1, height_m: 1}
  - {type: cylinder, name: c1, x_m: 10, y_m: 017, radius_m: 0.5, height_m: 1}
