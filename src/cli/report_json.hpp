// The --json outputs of `statics`, `check` and `catenary`, in one place so that the CLI and the Python module
// (src/python/floatdyn_module.cpp, which parses them into dicts) give the same data.
#pragma once

#include <string>

#include "models/mooring/catenary.hpp"
#include "src/system/equivalent_drag.hpp"
#include "src/system/model_check.hpp"
#include "src/system/model_statics.hpp"

namespace floatdyn::cli {

// {"platform": {"offset": [6]}, "lines": [{name, fairlead_tension, anchor_tension, seabed_length}],
//  "residual": max |R|, "unrestrained": [dof names]}
std::string statics_json(const StaticReport& report);

// The check report; `drag` (the equivalent drag in a current, check --current) may be null.
std::string check_json(const ModelCheck& check, const EquivalentDrag* drag);

// {fairlead_h, fairlead_v, anchor_h, anchor_v, seabed_length, fairlead_tension} in N and m.
std::string catenary_json(const CatenarySolution& solution);

}  // namespace floatdyn::cli
