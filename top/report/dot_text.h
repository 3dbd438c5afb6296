#pragma once
// DOT text shared by the block diagram and its units view.
#include <string>

namespace scalempa {

// A quoted DOT ID: names come from configs and variant registries, so nothing is assumed about
// them.
std::string dot_quoted(const std::string& s);

}  // namespace scalempa
