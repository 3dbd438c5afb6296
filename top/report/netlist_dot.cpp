#include "top/report/netlist_dot.h"

#include <cstdio>
#include <sstream>

namespace scalempa {
namespace {

// A DOT string: names come from configs and variant registries, so nothing is assumed about them.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      q += '\\';
      q += c;
    } else if (c == '\n') {
      q += "\\n";
    } else {
      q += c;
    }
  }
  return q + "\"";
}

std::string local(const std::string& name) {
  const auto dot = name.find('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

std::string memory_label(const DesignDescription& d, const MemoryStats& m) {
  std::string label = local(m.name) + "\n" + std::to_string(m.ports) + " port" +
                      (m.ports == 1 ? "" : "s") + ", latency " + std::to_string(m.latency);
  for (const PartInfo& p : d.parts) {
    if (p.family != "memory" || p.name != local(m.name)) continue;
    for (const SramBank& b : p.inventory.banks) {
      char kb[32];
      std::snprintf(kb, sizeof kb, "%.1f", b.kb());
      label += "\n" + b.bank + ": " + std::to_string(b.words) + " x " +
               std::to_string(b.word_bits) + " b, " + kb + " KB";
    }
  }
  return label;
}

}  // namespace

std::string netlist_dot(const DesignDescription& d) {
  std::ostringstream o;
  o << "digraph scalempa {\n"
    << "  rankdir=LR;\n"
    << "  node [fontname=\"Helvetica\", fontsize=10];\n"
    << "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (const PartInfo& p : d.parts) {
    if (p.family == "memory") continue;
    o << "  " << quoted(p.name) << " [shape=box, label=" << quoted(p.name + "\n" + p.variant)
      << "];\n";
  }
  for (const MemoryStats& m : d.memories) {
    o << "  " << quoted(local(m.name)) << " [shape=cylinder, label=" << quoted(memory_label(d, m))
      << "];\n";
  }
  for (const ChannelInfo& c : d.channels) {
    for (const std::string& w : c.writers) {
      o << "  " << quoted(w) << " -> " << quoted(c.reader)
        << " [label=" << quoted(c.name + " (" + std::to_string(c.depth) + ")") << "];\n";
    }
  }
  for (const PartInfo& p : d.parts) {
    for (const std::string& m : p.memories)
      o << "  " << quoted(p.name) << " -> " << quoted(m) << " [style=dashed];\n";
    for (const std::string& m : p.services)
      o << "  " << quoted(p.name) << " -> " << quoted(m) << " [style=dotted, label=\"calls\"];\n";
  }
  o << "}\n";
  return o.str();
}

}  // namespace scalempa
