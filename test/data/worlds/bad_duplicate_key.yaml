# Bad world fixture: a key given twice (line 9); yaml-cpp would keep the first value
name: bad
bounds: {x_min_m: -5, x_max_m: 30, y_min_m: -10, y_max_m: 10}
origin: {latitude_deg: 52.2, longitude_deg: 21.0, height_m: 100}
start: {x_m: 0, y_m: 0, yaw_deg: 0}
goal: {x_m: 20, y_m: 0}
obstacles:
  - {type: box, name: b1, x_m: 5, y_m: 0, length_m: 1, width_m: 1, height_m: 1}
  - {type: cylinder, name: c1, x_m: 10, y_m: 2, radius_m: 0.5, radius_m: 2, height_m: 1}
