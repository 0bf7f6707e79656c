# Teleoperation from the start: the operator drives the scripted commands of the paper drive.
name: teleop_drive
world: ../../../maps/paper.yaml
robot: ../../../experiments/robots/ibis.yaml
controller: ../../../experiments/controllers/ibis_default.yaml
operator: {start_mode: teleoperation, model: script, teleop_file: ../../../experiments/paper/teleop_drive.csv}
t_max_s: 40
runs: [{name: teleop, seed: 1}]
