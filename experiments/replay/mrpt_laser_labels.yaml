# Label map for the laser datasets that Debian's mrpt-common installs under
# /usr/share/mrpt/datasets/ (e.g. localization_demo.rawlog and
# "2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog"): sensory-frame logs whose scans
# carry no sensor label and whose odometry is the frames' CActionRobotMovement2D. Bound by class
# alone, onto the IBIS robot file (the recorded 180-degree scans are resampled onto the 101-beam
# model). Validate with: ibis validate experiments/replay/mrpt_laser_labels.yaml
robot: ../robots/ibis.yaml
bindings:
  scanner: {class: CObservation2DRangeScan}
  odometry: {class: CActionRobotMovement2D}
