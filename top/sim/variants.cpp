#include "top/sim/variants.h"

#include "models/util/input_error.h"

namespace scalempa {

#define SCALEMPA_VARIANT(family, name, factory, technique) \
  std::unique_ptr<sc_core::sc_module> factory(const char*, Netlist&);
#include "top/sim/variant_list.h"
#undef SCALEMPA_VARIANT

namespace {

struct Variant {
  const char* family;
  const char* name;
  ModuleFactory make;
  bool technique;
};

constexpr Variant kVariants[] = {
#define SCALEMPA_VARIANT(family, name, factory, technique) {#family, #name, &factory, technique},
#include "top/sim/variant_list.h"
#undef SCALEMPA_VARIANT
};

}  // namespace

std::vector<std::string> variant_names(const std::string& family) {
  std::vector<std::string> names;
  for (const Variant& v : kVariants) {
    if (family == v.family) names.emplace_back(v.name);
  }
  return names;
}

namespace {

const Variant& variant(const std::string& family, const std::string& name) {
  for (const Variant& v : kVariants) {
    if (family == v.family && name == v.name) return v;
  }
  std::string known;
  for (const auto& n : variant_names(family)) known += (known.empty() ? "" : ", ") + n;
  throw KeyError("architecture." + family + ".variant",
                 "unknown variant '" + name + "' (known: " + known + ")");
}

}  // namespace

ModuleFactory find_variant(const std::string& family, const std::string& name) {
  return variant(family, name).make;
}

bool variant_has_technique(const std::string& family, const std::string& name) {
  return variant(family, name).technique;
}

}  // namespace scalempa
