#pragma once
/// The controller's field table (io/field_table.h): every parameter of ControllerParams with its
/// key, unit, range, default, doc line and calibration bounds. The loader, the YAML writer,
/// `ibis defaults controller`, docs/parameters.md and `ibis calibrate` all read it.
#include <string>
#include <vector>

#include "ibis/control/params.h"
#include "ibis/io/field_table.h"

namespace ibis::control {

[[nodiscard]] const io::FieldTable<ControllerParams>& controllerTable();
/// The comment lines at the top of a written controller file.
[[nodiscard]] const std::vector<std::string>& controllerFileHeader();

}  // namespace ibis::control
