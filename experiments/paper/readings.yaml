# Candidate readings of the study's unpublished laws (docs/readings.md), for
#   ibis reconstruct experiments/paper/paper.yaml --readings experiments/paper/readings.yaml --out results/reconstruct --jobs 2
# Each reading is a set of overrides on the base controller file; `ibis reconstruct` calibrates
# every reading on Simulation 1 alone, then predicts Simulations 2 and 3 and scores them.
# `rests_on` is the statement of the study (as docs/study.md renders it) the reading rests on.
experiment: paper.yaml          # for `ibis validate`; ibis reconstruct uses its EXPERIMENT argument
description: "The study's unpublished laws: how a detected failure reaches the sub-behaviours"
# The base is the study reading's Simulation 1 fit (ibis calibrate, 4 starts x 16 iterations):
# it is start 0 of every reading's calibration. Readings that change only what a detected failure
# does leave Simulation 1 untouched (nothing fails in it), so their fit stays there; the others
# (WaterTank, an extra free gain) move from it. One start and 4 iterations keep the full run
# within ~25 minutes on two shared cores.
base: ../controllers/ibis_calibrated.yaml
calibrate_on: sim1
budget: {seeds: 3, starts: 1, max_iterations: 4}
readings:
  - name: study
    doc: "Today's reconstruction: a failed channel is left out of sub-behaviour 4, c4 = 0.4 alpha(n), alpha = 1 - (0.13 n)^0.88."
    rests_on: "The weights change only when a failure is detected and correctly diagnosed (Eqs. 2-4)."

  - name: alpha_linear
    doc: "alpha(n) = 1 - 0.13 n / 0.88."
    rests_on: "Eq. 4 contains the constants 1, 0.13 and 0.88 and the variable n, but its operators and layout are lost."
    controller: {alpha: {law: linear}}

  - name: alpha_power_n
    doc: "alpha(n) = 1 - 0.13 n^0.88."
    rests_on: "Eq. 4 contains the constants 1, 0.13 and 0.88 and the variable n, but its operators and layout are lost."
    controller: {alpha: {law: power_n}}

  - name: failure_distance_rf
    doc: "A failed rangefinder's 0.01 m still reaches sub-behaviour 2's nearest-obstacle distance (its clearance term): V falls to cap x proximity_speed_min."
    rests_on: "Sub-behaviour 2 sets the speed from the distances to the goal and to the nearest obstacle; the sensor interface sends the value 0.01 m in the normal data path; c2 is never adjusted."
    controller: {sub_behaviours: {speed: failure_distance_rf}}

  - name: failure_distance
    doc: "As failure_distance_rf, and the scanner's 0.01 m too."
    rests_on: "Sub-behaviour 2 sets the speed from the distances to the goal and to the nearest obstacle; the sensor interface sends the value 0.01 m in the normal data path; c2 is never adjusted."
    controller: {sub_behaviours: {speed: failure_distance}}

  - name: failure_cap_rf
    doc: "An explicit reduced top speed while a rangefinder failure is detected: V x 0.5 (readings.failure_speed_factor, a priori, not fitted)."
    rests_on: "A failed sensor is meant to lower the robot's top speed; in Simulation 2 the robot drove slower and more evenly."
    controller: {sub_behaviours: {speed: failure_cap_rf}}

  - name: failure_cap
    doc: "As failure_cap_rf, on any detected failure (the scanner's too)."
    rests_on: "A failed sensor is meant to lower the robot's top speed; in Simulation 2 the robot drove slower and more evenly."
    controller: {sub_behaviours: {speed: failure_cap}}

  - name: failed_max_proximity
    doc: "Sub-behaviour 4 reads a failed rangefinder as an obstacle at the nearest range (proximity 1), as its 0.01 m reading would be."
    rests_on: "Sub-behaviour 4 couples each rangefinder directly to the wheels; a failed sensor's interface sends 0.01 m in the normal data path."
    controller: {sub_behaviours: {braitenberg: failed_max_proximity}}

  - name: distance_rf_and_max_proximity
    doc: "failure_distance_rf and failed_max_proximity together: the 0.01 m reaches both sub-behaviours that read the rangefinders."
    rests_on: "The sensor interface sends the value 0.01 m in the normal data path; only the weights c3 and c4 are adjusted."
    controller: {sub_behaviours: {speed: failure_distance_rf, braitenberg: failed_max_proximity}}

  - name: distance_rf_share_free
    doc: "failure_distance_rf with the forward share sigma of sub-behaviours 3-4 also fitted (it sets how much c3 = 0 costs)."
    rests_on: "Sub-behaviour 2 sets the speed from the distances to the goal and to the nearest obstacle; the sensor interface sends the value 0.01 m in the normal data path; c2 is never adjusted."
    controller: {sub_behaviours: {speed: failure_distance_rf}}
    params: [semiautonomy_speed_max_mps, speed.proximity_slowdown_m, speed.proximity_speed_min, speed.goal_slowdown_distance_m,
             speed.obstacle_slowdown_distance_m, vfh.safety_distance_m, heading.gain_per_s, speed.avoid_speed_share]

  - name: water_tank_off
    doc: "No behaviour switching: go to goal and avoid obstacles throughout."
    rests_on: "If the current behaviour is not effective enough, a virtual water tank overflows and the robot switches to another behaviour (the law is not published)."
    controller: {water_tank: {enabled: false}}

  - name: water_tank_capacity_free
    doc: "The WaterTank's overflow level fitted on Simulation 1 with the other gains."
    rests_on: "If the current behaviour is not effective enough, a virtual water tank overflows and the robot switches to another behaviour (the law is not published)."
    params: [semiautonomy_speed_max_mps, speed.proximity_slowdown_m, speed.proximity_speed_min, speed.goal_slowdown_distance_m,
             speed.obstacle_slowdown_distance_m, vfh.safety_distance_m, heading.gain_per_s, water_tank.capacity_m]
