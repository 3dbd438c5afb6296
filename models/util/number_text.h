#pragma once
// A number as a message shows it: the shortest form of default stream output (1e-06, 0.5, 12).
#include <sstream>
#include <string>

namespace scalempa {

inline std::string number_text(double x) {
  std::ostringstream o;
  o << x;
  return o.str();
}

}  // namespace scalempa
