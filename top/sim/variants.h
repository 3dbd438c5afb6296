#pragma once
// Looks module variants up by family and name (see variant_list.h).
#include <string>
#include <vector>

#include "modules/common/module_factory.h"

namespace scalempa {

// Throws InputError naming the config key if the variant is unknown.
ModuleFactory find_variant(const std::string& family, const std::string& name);
std::vector<std::string> variant_names(const std::string& family);
// Whether the variant has its family's ScaleMPA technique on (T1, T2, T3; see variant_list.h).
bool variant_has_technique(const std::string& family, const std::string& name);

}  // namespace scalempa
