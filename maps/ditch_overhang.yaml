# Negative and floating obstacles. A ditch (0.8 m deep pit) crosses the straight route at x ~ 7 and
# extends north; an overhang bar at z in [0.6, 0.9] m (below the robot's 0.95 m top, above its
# down-tilted rangefinders' usual returns) crosses it at x ~ 13 and extends south. The route around
# both: pass south of the ditch (y < -1.5), then swing north of the bar's end (y > 1.5).
# The bar's supports stand outside this scene; only the bar itself is modelled.
name: ditch_overhang
bounds: {x_min_m: -5, x_max_m: 25, y_min_m: -10, y_max_m: 10}
origin: {latitude_deg: 52.2297, longitude_deg: 21.0122, height_m: 100}
start: {x_m: 0, y_m: 0, yaw_deg: 0}
goal: {x_m: 20, y_m: 0}
obstacles:
  # x in [6.25, 7.75], y in [-1.5, 3.5]
  - {type: hole, name: ditch, x_m: 7.0, y_m: 1.0, length_m: 1.5, width_m: 5.0, yaw_deg: 0, depth_m: 0.8}
  # x in [12.8, 13.2], y in [-3.5, 1.5], z in [0.6, 0.9]
  - {type: overhang, name: bar, x_m: 13.0, y_m: -1.0, length_m: 0.4, width_m: 5.0, yaw_deg: 0, z_min_m: 0.6, height_m: 0.3}
