# The IBIS robot (PIAP): platform and sensor suite. Loaded by ibis::sensors::loadRobot.
# Every key is required unless marked optional; unknown keys are errors.
# Frames: body B has x forward, y left, z up, origin on the ground under the body centre.
# Mounts: position x_m, y_m, z_m in B; yaw_deg (positive left), pitch_deg (positive tilts the
# sensor's x axis DOWN), roll_deg (ZYX order). yaw/pitch/roll are optional (default 0).
# Mounts must lie within the body box expanded by 0.5 m (x in +-1.15, y in +-0.925, z in [0, 1.45]).
name: ibis

platform:
  mass_kg: 295               # paper §1 (commercial version)
  length_m: 1.3
  width_m: 0.85
  height_m: 0.95
  track_m: 0.70              # left/right wheel centre distance (must be <= width_m)
  wheel_speed_max_mps: 2.78  # 10 km/h
  wheel_accel_max_mps2: 1.5
  wheel_lag_tau_s: 0.15      # first-order wheel-speed lag; 0 = instantaneous
  slip_track_factor: 1.4     # effective/geometric track (>= 1): skid-steer slip
  encoder_scale_error: 0.01  # encoders over-read wheel travel by 1 %

sensors:
  # 2D laser scanner (paper §2.2): 101 beams over 100 deg (1 deg spacing), 80 m, tilted down 4 deg.
  # From 0.70 m the centre beam meets flat ground at 0.70/sin(4 deg) = 10.0 m.
  scanner:
    name: scanner
    mount: {x_m: 0.55, y_m: 0.0, z_m: 0.70, yaw_deg: 0, pitch_deg: 4, roll_deg: 0}
    beams: 101
    fov_deg: 100
    range_min_m: 0.05
    range_max_m: 80
    noise_std_m: 0.01
    rate_hz: 20

  # Seven laser rangefinders, 0.5-10 m (paper §2.2; the layout is a best guess, the names follow
  # the paper's "FR"). Flat-ground range of a down-tilted unit: z_m / sin(pitch).
  #   FL, FC, FR  front edge (x 0.62), yawed +25 / 0 / -25 deg, down 8 / 6 / 8 deg:
  #               ground at 0.50/sin(8) = 3.59 m and 0.50/sin(6) = 4.78 m (convex and concave obstacles)
  #   FU          front, tilted UP 20 deg from 0.70 m: overhangs; nothing in open space
  #   SL, SR      body sides (y +-0.40), yawed +-80 deg, down 10 deg: ground at 0.50/sin(10) = 2.88 m
  #   B           rear (x -0.62), yaw 180 deg, down 8 deg: ground at 3.59 m
  rangefinders:
    - {name: FL, mount: {x_m: 0.62, y_m: 0.30, z_m: 0.50, yaw_deg: 25, pitch_deg: 8}, range_min_m: 0.5, range_max_m: 10, noise_std_m: 0.01, rate_hz: 20}
    - {name: FC, mount: {x_m: 0.62, y_m: 0.0, z_m: 0.50, yaw_deg: 0, pitch_deg: 6}, range_min_m: 0.5, range_max_m: 10, noise_std_m: 0.01, rate_hz: 20}
    - {name: FR, mount: {x_m: 0.62, y_m: -0.30, z_m: 0.50, yaw_deg: -25, pitch_deg: 8}, range_min_m: 0.5, range_max_m: 10, noise_std_m: 0.01, rate_hz: 20}
    - {name: FU, mount: {x_m: 0.62, y_m: 0.0, z_m: 0.70, yaw_deg: 0, pitch_deg: -20}, range_min_m: 0.5, range_max_m: 10, noise_std_m: 0.01, rate_hz: 20}
    - {name: SL, mount: {x_m: 0.0, y_m: 0.40, z_m: 0.50, yaw_deg: 80, pitch_deg: 10}, range_min_m: 0.5, range_max_m: 10, noise_std_m: 0.01, rate_hz: 20}
    - {name: SR, mount: {x_m: 0.0, y_m: -0.40, z_m: 0.50, yaw_deg: -80, pitch_deg: 10}, range_min_m: 0.5, range_max_m: 10, noise_std_m: 0.01, rate_hz: 20}
    - {name: B, mount: {x_m: -0.62, y_m: 0.0, z_m: 0.50, yaw_deg: 180, pitch_deg: 8}, range_min_m: 0.5, range_max_m: 10, noise_std_m: 0.01, rate_hz: 20}

  # Radar presence sensors, 2-15 m, binary (paper §2.2; count and layout not given). Level mounts,
  # so the ground never triggers them. cone_half_angle_deg in (0, 90).
  radars:
    - {name: radar_front, mount: {x_m: 0.60, y_m: 0.0, z_m: 0.40, yaw_deg: 0}, cone_half_angle_deg: 15, range_min_m: 2, range_max_m: 15, rate_hz: 10}
    - {name: radar_left, mount: {x_m: 0.55, y_m: 0.35, z_m: 0.40, yaw_deg: 45}, cone_half_angle_deg: 15, range_min_m: 2, range_max_m: 15, rate_hz: 10}
    - {name: radar_right, mount: {x_m: 0.55, y_m: -0.35, z_m: 0.40, yaw_deg: -45}, cone_half_angle_deg: 15, range_min_m: 2, range_max_m: 15, rate_hz: 10}

  # Tactile bumpers: a strip of depth_m on the front or rear face (side: front | rear).
  bumpers:
    - {name: bumper_front, side: front, depth_m: 0.05}
    - {name: bumper_rear, side: rear, depth_m: 0.05}

  # Localisation sensors (paper §2.1). name is optional for these (defaults gps, compass, ...).
  gps:
    rate_hz: 5
    noise_std_m: 0.3            # horizontal, per axis
    noise_vertical_std_m: 0.6
    antenna: {x_m: -0.30, y_m: 0.0, z_m: 1.10}   # lever arm
    satellites: 9
    hdop: 0.9
  compass: {rate_hz: 10, noise_std_deg: 1.0}       # tilt compensated
  inclinometer: {rate_hz: 10, noise_std_deg: 0.2}
  imu: {rate_hz: 100, gyro_noise_std_degps: 0.1, gyro_bias_degps: 0.05, accel_noise_std_mps2: 0.05}
  odometry: {rate_hz: 50}
