# The study's failures as suite conditions (ibis suite --faults): one rangefinder (FR, Simulation 2)
# and the laser scanner (Simulation 3), each with a communication error from 1 s on.
conditions:
  - {name: FR, faults: [{sensor: FR, type: comm_error, onset_s: 1.0}]}
  - {name: scanner, faults: [{sensor: scanner, type: comm_error, onset_s: 1.0}]}
