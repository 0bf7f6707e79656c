# A fault schedule for `ibis replay` / `ibis rawlog inject` (the experiment files' faults:
# vocabulary; times from the log's first time stamp): the scanner fails 20 s into the log.
faults:
  - {sensor: scanner, type: comm_error, onset_s: 20.0}
