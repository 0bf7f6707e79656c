# bad robot fixture: FC tilted 95 deg (line 8)
name: bad
platform: {mass_kg: 295, length_m: 1.3, width_m: 0.85, height_m: 0.95, track_m: 0.70, wheel_speed_max_mps: 2.78, wheel_accel_max_mps2: 1.5, wheel_lag_tau_s: 0.15, slip_track_factor: 1.4, encoder_scale_error: 0.01}
sensors:
  scanner: {name: scanner, mount: {x_m: 0.55, y_m: 0, z_m: 0.70, pitch_deg: 4}, beams: 101, fov_deg: 100, range_min_m: 0.05, range_max_m: 80, noise_std_m: 0.01, rate_hz: 20}
  rangefinders:
    - {name: FL, mount: {x_m: 0.62, y_m: 0.30, z_m: 0.50, yaw_deg: 25, pitch_deg: 8}, range_min_m: 0.5, range_max_m: 10, noise_std_m: 0.01, rate_hz: 20}
    - {name: FC, mount: {x_m: 0.62, y_m: 0.0, z_m: 0.50, pitch_deg: 95}, range_min_m: 0.5, range_max_m: 10, noise_std_m: 0.01, rate_hz: 20}
  radars:
    - {name: radar_front, mount: {x_m: 0.60, y_m: 0.0, z_m: 0.40}, cone_half_angle_deg: 15, range_min_m: 2, range_max_m: 15, rate_hz: 10}
  bumpers:
    - {name: bumper_front, side: front, depth_m: 0.05}
  gps: {rate_hz: 5, noise_std_m: 0.3, noise_vertical_std_m: 0.6, antenna: {x_m: -0.30, y_m: 0.0, z_m: 1.10}, satellites: 9, hdop: 0.9}
  compass: {rate_hz: 10, noise_std_deg: 1.0}
  inclinometer: {rate_hz: 10, noise_std_deg: 0.2}
  imu: {rate_hz: 100, gyro_noise_std_degps: 0.1, gyro_bias_degps: 0.05, accel_noise_std_mps2: 0.05}
  odometry: {rate_hz: 50}
