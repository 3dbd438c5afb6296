#pragma once
// The arithmetic of the datapath (the paper's is 16-bit, "the same numerical precision
// as MOPED"). `float`: double precision, charged as 16-bit units. `fixed`: configurations,
// distances and costs (models/fixed/config_words.h), forward kinematics
// (models/fixed/fixed_kinematics.h) and the SAT (models/fixed/fixed_sat.h) compute in
// `bits`-wide fixed-point words, the kinematics and SAT conservatively, so what is planned
// changes with the width and no colliding pair is ever called free. Area and energy follow
// `bits` (models/power/power_model.h, Design::word_bits). It changes what is planned, so the
// planner gets it too (PlannerConfig::datapath, copied by RunConfig).
#include <string>

#include "models/config/visitor.h"

namespace scalempa {

struct DatapathConfig {
  std::string format = "float";
  int bits = 16;

  bool fixed() const { return format == "fixed"; }

  template <class V>
  void visit(V& v) {
    v.text("format", format, {"float", "fixed"}, "datapath arithmetic: float or fixed point");
    v.integer("bits", bits, between(2, 32), "fixed-point word width");
    v.check(fixed() || bits == 16, "bits",
            "only a fixed datapath has another width than 16 (format: fixed)");
  }
};

}  // namespace scalempa
