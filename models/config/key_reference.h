#pragma once
// The reference of every config key — path, value in the given config, accepted range and what
// it means — written from the structs' own visit(), so the documented ranges are the enforced
// ones (`scalempa keys`).
#include <string>

#include "models/config/run_config.h"

namespace scalempa {

// A Markdown table, one row per key (list items: the first item's keys, as `joints.0.name`).
std::string key_reference(const RunConfig& config);

}  // namespace scalempa
