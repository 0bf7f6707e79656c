# Bad world fixture: bounds 10 km wide (line 3)
name: huge
bounds: {x_min_m: -5, x_max_m: 10000, y_min_m: -10, y_max_m: 10}
origin: {latitude_deg: 52.2, longitude_deg: 21.0, height_m: 100}
start: {x_m: 0, y_m: 0, yaw_deg: 0}
goal: {x_m: 20, y_m: 0}
