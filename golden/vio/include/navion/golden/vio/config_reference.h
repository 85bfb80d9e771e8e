// The configuration reference: every key of a VioConfig file with its type,
// default and range, taken from the fields() lists of the parameter structs
// (the one table of allowed values), and the Markdown page docs/config.md
// made from it (`navion config --markdown`).
#pragma once

#include <string>
#include <vector>

#include "navion/golden/common/yaml_params.h"
#include "navion/golden/vio/config.h"

namespace navion::golden::vio {

// Every key in file order of sections (vio, be, imu, ft, fd, ur, sm, gv,
// keyframe, stages), the values those of `c`.
std::vector<FieldInfo> config_fields(const VioConfig& c = {});

// docs/config.md.
std::string config_reference_markdown();

}  // namespace navion::golden::vio
