#include "top/report/netlist_dot.h"

#include <cstdio>
#include <sstream>

#include "top/report/dot_text.h"
#include "top/report/netlist_dot_units.h"

namespace scalempa {
namespace {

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

std::optional<DotDetail> dot_detail(const std::string& value) {
  if (value == "modules") return DotDetail::kModules;
  if (value == "units") return DotDetail::kUnits;
  return std::nullopt;
}

std::string netlist_dot(const DesignDescription& d, DotDetail detail) {
  std::ostringstream o;
  o << "digraph scalempa {\n"
    << "  rankdir=LR;\n";
  // Edges from a whole cluster (the shared distance units) need it.
  if (detail == DotDetail::kUnits) o << "  compound=true;\n";
  o << "  node [fontname=\"Helvetica\", fontsize=10];\n"
    << "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (const PartInfo& p : d.parts) {
    if (p.family == "memory") continue;
    if (detail == DotDetail::kUnits) {
      module_cluster(o, d, p);
      continue;
    }
    o << "  " << dot_quoted(p.name)
      << " [shape=box, label=" << dot_quoted(p.name + "\n" + p.variant) << "];\n";
  }
  for (const MemoryStats& m : d.memories) {
    o << "  " << dot_quoted(local(m.name))
      << " [shape=cylinder, label=" << dot_quoted(memory_label(d, m)) << "];\n";
  }
  for (const ChannelInfo& c : d.channels) {
    for (const std::string& w : c.writers) {
      o << "  " << dot_quoted(w) << " -> " << dot_quoted(c.reader)
        << " [label=" << dot_quoted(c.name + " (" + std::to_string(c.depth) + ")") << "];\n";
    }
  }
  for (const PartInfo& p : d.parts) {
    for (const std::string& m : p.memories)
      o << "  " << dot_quoted(p.name) << " -> " << dot_quoted(m) << " [style=dashed];\n";
    for (const std::string& m : p.services)
      o << "  " << dot_quoted(p.name) << " -> " << dot_quoted(m)
        << " [style=dotted, label=\"calls\"];\n";
  }
  o << "}\n";
  return o.str();
}

}  // namespace scalempa
