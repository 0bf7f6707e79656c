#pragma once
/// Design-matrix sweeps: `design: FILE.csv` in a sweep file (instead of `factors:`) gives one
/// episode per row, in row order, for Sobol/Morris samples and any hand-made design.
///
///   seed,world,FR.onset_s,FR.type,FR.bias_m,scanner.onset_s
///   1,,12.5,bias,-0.5,none
///   2,../maps/paper.yaml,,,,3.0
///
///  - seed (required): an integer >= 0;
///  - world (optional): a world file relative to the design file; empty = the base experiment's;
///  - <sensor>.onset_s: when that sensor fails, in [0, t_max_s]; empty or `none` = it does not;
///  - <sensor>.<key>: any other key of that sensor's fault (type, bias_m, sigma_m, ...), used
///    only in rows where the sensor fails; type defaults to comm_error (radars: off).
/// Every row is validated before anything runs: an unknown column, a bad value or a fault the
/// sensor cannot take is a ConfigError at design.csv:line (exit 2).
#include <string>

#include "ibis/io/yaml.h"
#include "ibis/sweep/sweep.h"

namespace ibis::sweep {

/// Fills spec.bases, world_names, fault_template_names and episodes from the design file named
/// by `design` (a scalar of the sweep file); `base` is the sweep's base experiment.
void expandDesign(const io::Node& design, const experiment::ExperimentSpec& base, SweepSpec& spec);

}  // namespace ibis::sweep
