#include "top/report/netlist_text.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <sstream>

namespace scalempa {
namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string pad(const std::string& s, std::size_t width) {
  return s.size() >= width ? s + " " : s + std::string(width - s.size(), ' ');
}

std::string rpad(const std::string& s, std::size_t width) {
  return s.size() >= width ? " " + s : std::string(width - s.size(), ' ') + s;
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : sep) + i;
  return s;
}

// SystemC names carry the top module's prefix ("scalempa."); the netlist names parts without it.
std::string local(const std::string& name) {
  const auto dot = name.find('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

// Items joined by `sep` into lines of at most `width` characters, each indented by `indent`.
void wrap(std::ostream& o, const std::vector<std::string>& items, const std::string& indent,
          const std::string& sep = ",", std::size_t width = 100) {
  std::string line;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string item = items[i] + (i + 1 < items.size() ? sep : "");
    if (!line.empty() && indent.size() + line.size() + 1 + item.size() > width) {
      o << indent << line << "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + item;
  }
  if (!line.empty()) o << indent << line << "\n";
}

std::string bank_text(const SramBank& b) {
  return b.bank + " " + std::to_string(b.words) + " x " + std::to_string(b.word_bits) + " b (" +
         fixed(b.kb(), 1) + " KB)";
}

// The per-lane and per-unit stage buffers differ only in their index (ns_lane0_collect,
// ns_lane1_collect): one entry "ns_lane{0..1}_collect" per run of equal depth keeps a wide design
// readable, and every FIFO stays visible.
std::vector<std::string> fifo_entries(const std::vector<std::string>& names,
                                      const std::vector<int>& depths) {
  struct Group {
    std::string head, tail;
    int depth;
    std::vector<long> indices;
  };
  const auto digit = [](unsigned char c) { return std::isdigit(c) != 0; };
  std::vector<Group> groups;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    const auto first = std::find_if(name.begin(), name.end(), digit);
    const auto last = std::find_if_not(first, name.end(), digit);
    // "x01" is not an index: rendering it back would give "x1".
    const bool indexed =
        first != name.end() && last - first <= 9 && (*first != '0' || last - first == 1);
    if (!indexed) {
      groups.push_back({name, "", depths[i], {}});
      continue;
    }
    const std::string head(name.begin(), first), tail(last, name.end());
    const long index = std::stol(std::string(first, last));
    const auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& x) {
      return !x.indices.empty() && x.head == head && x.tail == tail && x.depth == depths[i] &&
             x.indices.back() + 1 == index;
    });
    if (g == groups.end()) {
      groups.push_back({head, tail, depths[i], {index}});
    } else {
      g->indices.push_back(index);
    }
  }
  std::vector<std::string> out;
  for (const Group& g : groups) {
    std::string name = g.head;
    if (g.indices.size() == 1) {
      name += std::to_string(g.indices[0]) + g.tail;
    } else if (!g.indices.empty()) {
      name += "{" + std::to_string(g.indices.front()) + ".." + std::to_string(g.indices.back()) +
              "}" + g.tail;
    }
    out.push_back(name + " " + std::to_string(g.depth));
  }
  return out;
}

const PartInfo* memory_part(const DesignDescription& d, const std::string& name) {
  for (const PartInfo& p : d.parts)
    if (p.family == "memory" && p.name == local(name)) return &p;
  return nullptr;
}

void modules(std::ostream& o, const DesignDescription& d) {
  o << "modules (name, family, variant -> the memories it links)\n";
  for (const PartInfo& p : d.parts) {
    if (p.family == "memory") continue;
    o << "  " << pad(p.name, 20) << pad(p.family, 17);
    if (p.memories.empty()) {
      o << p.variant;
    } else {
      o << pad(p.variant, 12) << "-> " << join(p.memories, ", ");
    }
    o << "\n";
  }
}

void channels(std::ostream& o, const DesignDescription& d) {
  o << "channels (depth x width bits: writers -> reader)\n";
  for (const ChannelInfo& c : d.channels) {
    o << "  " << pad(c.name, 14) << rpad(std::to_string(c.depth), 3) << " x "
      << pad(std::to_string(c.width_bits) + " b", 7) << join(c.writers, ", ") << " -> " << c.reader
      << "\n";
  }
}

void fifos(std::ostream& o, const DesignDescription& d) {
  o << "fifos (" << d.fifos.size() << ", name depth; {0..1}: one per lane or unit)\n";
  // By owner: the top level's channels first, then each module's stage buffers.
  struct Owner {
    std::string name;
    std::vector<std::string> fifos;
    std::vector<int> depths;
  };
  std::vector<Owner> owners{{"channels", {}, {}}};
  for (const FifoStats& f : d.fifos) {
    const std::string name = local(f.name);
    const auto dot = name.find('.');
    const std::string owner = dot == std::string::npos ? "channels" : name.substr(0, dot);
    auto it =
        std::find_if(owners.begin(), owners.end(), [&](const Owner& x) { return x.name == owner; });
    if (it == owners.end()) it = owners.insert(owners.end(), {owner, {}, {}});
    it->fifos.push_back(dot == std::string::npos ? name : name.substr(dot + 1));
    it->depths.push_back(f.depth);
  }
  for (const Owner& owner : owners) {
    if (owner.fifos.empty()) continue;
    const std::vector<std::string> entries = fifo_entries(owner.fifos, owner.depths);
    o << "  " << owner.name << ":\n";
    wrap(o, entries, "    ");
  }
}

void memories(std::ostream& o, const DesignDescription& d) {
  o << "memories (ports, latency in cycles: banks, words x word bits)\n";
  for (const MemoryStats& m : d.memories) {
    std::vector<std::string> banks;
    if (const PartInfo* p = memory_part(d, m.name)) {
      for (const SramBank& b : p->inventory.banks) banks.push_back(bank_text(b));
    }
    const std::string head = "  " + pad(local(m.name), 27) + std::to_string(m.ports) +
                             (m.ports == 1 ? " port" : " ports") + ", latency " +
                             std::to_string(m.latency) + ": ";
    if (head.size() + join(banks, "; ").size() <= 100) {
      o << head << join(banks, "; ") << "\n";
      continue;
    }
    // One bank a line, aligned, rather than a line too wide for the terminal.
    for (std::size_t i = 0; i < banks.size(); ++i) {
      o << (i == 0 ? head : std::string(head.size(), ' ')) << banks[i]
        << (i + 1 < banks.size() ? ";" : "") << "\n";
    }
  }
}

void inventory(std::ostream& o, const DesignDescription& d) {
  o << "inventory (per part; name: count primitive; FIFOs, their bits; SRAM banks)\n";
  for (const PartInfo& p : d.parts) {
    const ModuleDesign& m = p.inventory;
    std::vector<std::string> items;
    for (const Part& part : m.parts) {
      items.push_back(part.name + ": " + std::to_string(part.count) + " " +
                      primitive_name(part.primitive));
    }
    std::int64_t fifo_bits = 0;
    for (const FifoPart& f : m.fifos) fifo_bits += std::int64_t{f.depth} * f.width_bits;
    if (!m.fifos.empty()) {
      items.push_back("FIFOs: " + std::to_string(m.fifos.size()) + ", " +
                      std::to_string(fifo_bits) + " bits");
    }
    for (const SramBank& b : m.banks) items.push_back("SRAM " + bank_text(b));
    // Area is by module: a part reported under another module's name is summed into that one.
    o << "  " << p.name << (m.name != p.name ? " (area under " + m.name + ")" : "") << "\n";
    wrap(o, items, "    ", ";");
  }
}

// How each memory bank is built: its macros, their ports, and the select logic tiling needs.
void macros(std::ostream& o, const AreaResult& a) {
  o << "SRAM macros (per bank: macros columns x rows, ports, word banks, select gates; mm2)\n";
  for (const ModuleArea& m : a.modules) {
    for (const BankArea& b : m.banks) {
      if (b.columns == 0) continue;
      o << "  " << pad(b.bank.memory + "." + b.bank.bank, 34) << b.columns << " x " << b.rows
        << " of " << b.macro_width << " b x " << fixed(b.macro_kb, 2) << " KB, "
        << std::max(1, b.bank.ports) << (b.bank.ports > 1 ? " ports" : " port") << " (area x"
        << fixed(b.port_factors.area, 2) << "), " << std::max(1, b.bank.interleave_ways)
        << (b.bank.interleave_ways > 1 ? " banks, " : " bank, ") << b.select_gates
        << " select gates: " << fixed(b.area_um2 * 1e-6, 3) << "\n";
    }
  }
}

void area(std::ostream& o, const AreaResult& a) {
  std::size_t width = 8;
  for (const ModuleArea& m : a.modules) width = std::max(width, m.name.size() + 1);
  const auto row = [&](const std::string& name, const std::string& mm2, const std::string& mul,
                       const std::string& add, const std::string& cmp, const std::string& kb) {
    o << "  " << pad(name, width) << rpad(mm2, 7) << rpad(mul, 6) << rpad(add, 6) << rpad(cmp, 6)
      << rpad(kb, 9) << "\n";
  };
  const auto numbers = [&](const std::string& name, double um2, std::int64_t mul, std::int64_t add,
                           std::int64_t cmp, double kb) {
    row(name, fixed(um2 * 1e-6, 3), std::to_string(mul), std::to_string(add), std::to_string(cmp),
        fixed(kb, 1));
  };
  o << "area (" << a.tech << ", " << a.dof
    << "-DOF datapaths; multipliers, adders, comparators, SRAM)\n";
  row("module", "mm2", "mul", "add", "cmp", "SRAM KB");
  for (const ModuleArea& m : a.modules)
    numbers(m.name, m.area_um2, m.multipliers, m.adders, m.comparators, m.sram_kb);
  numbers("total", a.area_um2, a.multipliers, a.adders, a.comparators, a.sram_kb);
}

}  // namespace

std::string netlist_text(const std::string& title, const DesignDescription& d,
                         const AreaResult& a) {
  std::ostringstream o;
  o << "# " << title << "\n";
  for (const auto section : {modules, channels, fifos, memories, inventory}) {
    o << "\n";
    section(o, d);
  }
  o << "\n";
  macros(o, a);
  o << "\n";
  area(o, a);
  return o.str();
}

std::string resources_text(const std::vector<Resource>& resources,
                           const nlohmann::ordered_json& architecture) {
  std::ostringstream o;
  o << "resources (what bench-resources halves and doubles; each costs area or energy, or says "
       "why not)\n";
  for (const Resource& r : resources) {
    const nlohmann::ordered_json* j = &architecture;
    std::istringstream parts(r.key);
    for (std::string part; std::getline(parts, part, '.');) j = &(*j)[part];
    o << "  " << pad(r.key, 44) << rpad(j->dump(), 5);
    if (!r.free_reason.empty()) o << "  free: " << r.free_reason;
    o << "\n";
  }
  return o.str();
}

}  // namespace scalempa
