#include "models/power/power_model.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "models/util/input_error.h"
#include "models/util/integer_math.h"

namespace scalempa {
namespace {

using Json = nlohmann::ordered_json;

std::string last_component(const std::string& name) {
  const auto dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

}  // namespace

const char* primitive_name(Primitive p) {
  switch (p) {
    case Primitive::kMultiplier:
      return "multiplier16";
    case Primitive::kAdder:
      return "adder16";
    case Primitive::kComparator:
      return "comparator16";
    case Primitive::kRegisterBit:
      return "register_bit";
    case Primitive::kFifoBit:
      return "fifo_bit";
    case Primitive::kLfsr:
      return "lfsr16";
  }
  return "?";
}

double width_factor(Primitive p, int word_bits) {
  const double w = word_bits / 16.0;
  switch (p) {
    case Primitive::kMultiplier:
      return w * w;
    case Primitive::kAdder:
    case Primitive::kComparator:
    case Primitive::kLfsr:
      return w;
    case Primitive::kRegisterBit:
    case Primitive::kFifoBit:
      break;
  }
  return 1;
}

void add_to_design(Design& design, ModuleDesign part) {
  for (ModuleDesign& m : design.modules) {
    if (m.name != part.name) continue;
    if (!part.note.empty()) m.note += (m.note.empty() ? "" : "; ") + part.note;
    for (Part& p : part.parts) m.parts.push_back(std::move(p));
    for (FifoPart& f : part.fifos) m.fifos.push_back(std::move(f));
    for (SramBank& b : part.banks) m.banks.push_back(std::move(b));
    return;
  }
  design.modules.push_back(std::move(part));
}

// ---- Area ----

namespace {

struct PrimitiveFigures {
  double area_um2, leakage_uw, clock_pj;
};

PrimitiveFigures figures(const TechTable& t, Primitive p) {
  switch (p) {
    case Primitive::kMultiplier:
      return {t.multiplier16.area_um2, t.multiplier16.leakage_uw, 0};
    case Primitive::kAdder:
      return {t.adder16.area_um2, t.adder16.leakage_uw, 0};
    case Primitive::kComparator:
      return {t.comparator16.area_um2, t.comparator16.leakage_uw, 0};
    case Primitive::kRegisterBit:
      return {t.register_bit.area_um2, t.register_bit.leakage_uw, t.register_bit.clock_pj};
    case Primitive::kFifoBit:
      return {t.fifo_bit.area_um2, t.fifo_bit.leakage_uw, t.fifo_bit.clock_pj};
    case Primitive::kLfsr:
      return {t.lfsr16.area_um2, t.lfsr16.leakage_uw, t.lfsr16.clock_pj};
  }
  return {0, 0, 0};
}

void add_part(ModuleArea& m, const TechTable& t, int word_bits, const std::string& name,
              Primitive p, std::int64_t count) {
  PrimitiveFigures fig = figures(t, p);
  const double scale = width_factor(p, word_bits);
  fig.area_um2 *= scale;
  fig.leakage_uw *= scale;
  fig.clock_pj *= scale;
  PartArea part{name, p, count, fig.area_um2 * count, fig.leakage_uw * count};
  m.area_um2 += part.area_um2;
  m.compute_um2 += part.area_um2;
  if (p == Primitive::kFifoBit) m.fifo_um2 += part.area_um2;
  m.leakage_uw += part.leakage_uw;
  m.clock_pj_per_cycle += fig.clock_pj * count;
  if (p == Primitive::kMultiplier) m.multipliers += count;
  if (p == Primitive::kAdder) m.adders += count;
  if (p == Primitive::kComparator) m.comparators += count;
  m.parts.push_back(std::move(part));
}

BankArea cut_into_macros(const SramBank& bank, const TechTable& t) {
  BankArea b;
  b.bank = bank;
  if (bank.words <= 0 || bank.word_bits <= 0) return b;
  const std::int64_t banks = std::max(1, bank.interleave_ways);
  const std::int64_t ports = std::max(1, bank.ports);
  b.columns = static_cast<int>(
      ceil_div(bank.word_bits, static_cast<std::int64_t>(t.sram_macro.max_width_bits)));
  b.macro_width = static_cast<int>(ceil_div(bank.word_bits, b.columns));
  // The most words a macro of the table holds at this width; a word bank larger than that is
  // tiled from several rows of macros.
  const std::int64_t most = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::floor(t.sram_macro.max_macro_kb * 8192.0 / b.macro_width)));
  const std::int64_t bank_words = ceil_div(bank.words, banks);
  const std::int64_t rows_per_bank = ceil_div(bank_words, most);
  b.rows = static_cast<int>(banks * rows_per_bank);
  const std::int64_t words_per_macro = ceil_div(bank_words, rows_per_bank);
  b.macro_kb = static_cast<double>(words_per_macro) * b.macro_width / 8.0 / 1024.0;
  SramFigures single;
  try {
    single = sram_figures(t, b.macro_kb, b.macro_width);
  } catch (const InputError& e) {
    throw KeyError(bank.key, bank.memory + " (" + bank.bank + ": " + std::to_string(bank.words) +
                                 " words of " + std::to_string(bank.word_bits) +
                                 " bits) needs macros the table lacks: " + e.what());
  }
  try {
    b.port_factors = sram_port_factors(t, static_cast<int>(ports));
  } catch (const InputError& e) {
    throw KeyError(bank.ports_key.empty() ? bank.key : bank.ports_key,
                   bank.memory + " (" + bank.bank + ") needs macros the table lacks: " + e.what());
  }
  const SramPortFactors& f = b.port_factors;
  b.macro = {single.read_pj * f.read, single.write_pj * f.write, single.leakage_uw * f.leakage,
             single.area_um2 * f.area};
  // Select logic: per port a rows:1 multiplexer tree over the word and a decoder of one gate
  // per row; with word banks per port a bank decoder and per bank an arbiter among the ports,
  // a gate per port and bank each.
  if (b.rows > 1) {
    b.select_gates += ports * (b.rows - 1) * bank.word_bits + ports * b.rows;
    b.select_levels = static_cast<int>(std::ceil(std::log2(static_cast<double>(b.rows)) - 1e-12));
  }
  if (banks > 1) b.select_gates += 2 * ports * banks;
  const int macros = b.columns * b.rows;
  const double select_um2 = static_cast<double>(b.select_gates) * t.mux2_bit.area_um2;
  b.area_um2 = macros * b.macro.area_um2 + select_um2;
  b.leakage_uw =
      macros * b.macro.leakage_uw + static_cast<double>(b.select_gates) * t.mux2_bit.leakage_uw;
  // An access drives its word through the select tree's levels (the write data likewise to the
  // row it writes).
  const double select_pj = b.select_levels * bank.word_bits * t.mux2_bit.energy_pj;
  b.read_pj = b.columns * b.macro.read_pj + select_pj;
  b.write_pj = b.columns * b.macro.write_pj + select_pj;
  return b;
}

}  // namespace

const ModuleArea& AreaResult::module(const std::string& name) const {
  for (const ModuleArea& m : modules) {
    if (m.name == name) return m;
  }
  throw std::logic_error("power model: no module " + name);
}

const ModuleEnergy& EnergyResult::module(const std::string& name) const {
  for (const ModuleEnergy& m : modules) {
    if (m.name == name) return m;
  }
  throw std::logic_error("power model: no module " + name);
}

AreaResult evaluate_area(const Design& design, const TechTable& t) {
  if (!t.loaded()) throw InputError("no technology table loaded (architecture.tech)");
  AreaResult r;
  r.tech = t.name;
  r.dof = design.dof;
  r.word_bits = design.word_bits;
  for (const ModuleDesign& md : design.modules) {
    ModuleArea m;
    m.name = md.name;
    m.note = md.note;
    for (const Part& p : md.parts) add_part(m, t, design.word_bits, p.name, p.primitive, p.count);
    for (const FifoPart& f : md.fifos) {
      add_part(m, t, design.word_bits, "FIFO " + f.name, Primitive::kFifoBit,
               static_cast<std::int64_t>(f.depth) * f.width_bits);
      m.fifos.push_back(f);
    }
    for (const SramBank& bank : md.banks) {
      BankArea b = cut_into_macros(bank, t);
      m.area_um2 += b.area_um2;
      m.buffer_um2 += b.area_um2;
      m.leakage_uw += b.leakage_uw;
      m.sram_kb += bank.kb();
      m.banks.push_back(std::move(b));
    }
    r.area_um2 += m.area_um2;
    r.compute_um2 += m.compute_um2;
    r.fifo_um2 += m.fifo_um2;
    r.buffer_um2 += m.buffer_um2;
    r.leakage_uw += m.leakage_uw;
    r.clock_pj_per_cycle += m.clock_pj_per_cycle;
    r.sram_kb += m.sram_kb;
    r.multipliers += m.multipliers;
    r.adders += m.adders;
    r.comparators += m.comparators;
    r.modules.push_back(std::move(m));
  }
  return r;
}

// ---- Energy ----

RunActivity activity_between(const RunActivity& before, const RunActivity& after) {
  if (before.banks.size() != after.banks.size() || before.fifos.size() != after.fifos.size())
    throw std::logic_error("activity_between: snapshots of different designs");
  RunActivity d = after;
  d.cycles = 0;
  for (const auto& [module, o] : before.operations) d.operations[module].add(o, -1);
  for (std::size_t i = 0; i < d.banks.size(); ++i) {
    d.banks[i].reads -= before.banks[i].reads;
    d.banks[i].writes -= before.banks[i].writes;
    d.banks[i].offchip_bytes -= before.banks[i].offchip_bytes;
  }
  for (std::size_t i = 0; i < d.fifos.size(); ++i) {
    d.fifos[i].pushes -= before.fifos[i].pushes;
    d.fifos[i].pops -= before.fifos[i].pops;
  }
  return d;
}

EnergyResult evaluate_energy(const AreaResult& area, const TechTable& t, const RunActivity& a) {
  EnergyResult r;
  r.seconds = a.clock_mhz > 0 ? static_cast<double>(a.cycles) / (a.clock_mhz * 1e6) : 0.0;
  std::map<std::string, OperationCounts> ops;
  for (const ModuleArea& m : area.modules) ops[m.name];
  for (const auto& [name, o] : a.operations) {
    if (!ops.count(name)) {
      throw std::logic_error("power model: actions of '" + name +
                             "', which is in no module's design");
    }
    ops[name].add(o);
  }

  // Which module owns each FIFO and bank.
  std::map<std::string, std::pair<const ModuleArea*, int>> fifo_owner;  // name -> module, width
  std::map<std::pair<std::string, std::string>, std::pair<const ModuleArea*, const BankArea*>>
      bank_owner;
  for (const ModuleArea& m : area.modules) {
    for (const FifoPart& f : m.fifos) fifo_owner[f.name] = {&m, f.width_bits};
    for (const BankArea& b : m.banks) bank_owner[{b.bank.memory, b.bank.bank}] = {&m, &b};
  }
  std::map<std::string, double> memory_pj;
  for (const FifoActivity& f : a.fifos) {
    const auto it = fifo_owner.find(last_component(f.name));
    if (it == fifo_owner.end()) {
      throw std::logic_error("power model: the FIFO '" + f.name +
                             "' of the timed model is in no module's design");
    }
    OperationCounts& o = ops[it->second.first->name];
    o.fifo_pushes += static_cast<double>(f.pushes);
    o.fifo_pops += static_cast<double>(f.pops);
    memory_pj[it->second.first->name] +=
        it->second.second * (f.pushes * t.fifo_bit.write_pj + f.pops * t.fifo_bit.read_pj);
  }
  for (const BankActivity& b : a.banks) {
    const auto it = bank_owner.find({last_component(b.memory), b.bank});
    if (it == bank_owner.end()) {
      throw std::logic_error("power model: the memory bank '" + b.memory + "." + b.bank +
                             "' of the timed model is in no module's design");
    }
    const BankArea& bank = *it->second.second;
    if (bank.columns == 0 && b.reads + b.writes > 0) {
      throw std::logic_error("power model: accesses to the empty memory bank '" + b.memory + "." +
                             b.bank + "'");
    }
    OperationCounts& o = ops[it->second.first->name];
    o.sram_reads += static_cast<double>(b.reads);
    o.sram_writes += static_cast<double>(b.writes);
    if (b.offchip_bytes > 0 && !given(t.offchip_byte.energy_pj)) {
      throw KeyError("architecture.tech.offchip_byte",
                     "missing: " + b.memory + " moves bytes to its backing store");
    }
    memory_pj[it->second.first->name] +=
        b.reads * bank.read_pj + b.writes * bank.write_pj +
        static_cast<double>(b.offchip_bytes) * t.offchip_byte.energy_pj;
  }

  for (const ModuleArea& m : area.modules) {
    ModuleEnergy e;
    e.name = m.name;
    e.operations = ops[m.name];
    const OperationCounts& o = e.operations;
    const int w = area.word_bits;
    e.dynamic_pj =
        o.multiplies * t.multiplier16.energy_pj * width_factor(Primitive::kMultiplier, w) +
        o.additions * t.adder16.energy_pj * width_factor(Primitive::kAdder, w) +
        o.comparisons * t.comparator16.energy_pj * width_factor(Primitive::kComparator, w) +
        o.register_bits_written * t.register_bit.write_pj +
        o.buffer_bits_written * t.fifo_bit.write_pj + o.buffer_bits_read * t.fifo_bit.read_pj +
        o.lfsr_steps * t.lfsr16.write_pj * width_factor(Primitive::kLfsr, w) + memory_pj[m.name];
    e.clock_pj = m.clock_pj_per_cycle * static_cast<double>(a.cycles);
    e.leakage_pj = m.leakage_uw * 1e-6 * r.seconds * 1e12;
    r.dynamic_pj += e.dynamic_pj;
    r.clock_pj += e.clock_pj;
    r.leakage_pj += e.leakage_pj;
    r.modules.push_back(std::move(e));
  }
  return r;
}

// ---- Report ----

namespace {

double share(double part, double whole) {
  return whole > 0 ? part / whole : 0.0;
}

}  // namespace

Json area_json(const AreaResult& area, const EnergyResult& energy, std::int64_t plans) {
  Json modules = Json::array();
  for (const ModuleArea& m : area.modules) {
    Json parts = Json::array();
    for (const PartArea& p : m.parts) {
      parts.push_back({{"name", p.name},
                       {"primitive", primitive_name(p.primitive)},
                       {"count", p.count},
                       {"area_um2", p.area_um2}});
    }
    Json banks = Json::array();
    for (const BankArea& b : m.banks) {
      banks.push_back({{"memory", b.bank.memory},
                       {"bank", b.bank.bank},
                       {"words", b.bank.words},
                       {"word_bits", b.bank.word_bits},
                       {"kb", b.bank.kb()},
                       {"ports", std::max(1, b.bank.ports)},
                       {"word_banks", std::max(1, b.bank.interleave_ways)},
                       {"macros",
                        {{"columns", b.columns},
                         {"rows", b.rows},
                         {"width_bits", b.macro_width},
                         {"kb", b.macro_kb},
                         {"port_area_factor", b.port_factors.area}}},
                       {"select_gates", b.select_gates},
                       {"area_um2", b.area_um2},
                       {"read_pj", b.read_pj},
                       {"write_pj", b.write_pj},
                       {"leakage_uw", b.leakage_uw}});
    }
    modules.push_back({{"name", m.name},
                       {"holds", m.note},
                       {"mm2", m.area_um2 * 1e-6},
                       {"share", share(m.area_um2, area.area_um2)},
                       {"compute_mm2", m.compute_um2 * 1e-6},
                       {"flipflop_buffers_mm2", m.fifo_um2 * 1e-6},
                       {"buffers_mm2", m.buffer_um2 * 1e-6},
                       {"sram_kb", m.sram_kb},
                       {"multipliers", m.multipliers},
                       {"adders", m.adders},
                       {"comparators", m.comparators},
                       {"parts", parts},
                       {"banks", banks}});
  }
  const double mm2 = area.area_um2 * 1e-6;
  const double plans_per_second =
      energy.seconds > 0 ? static_cast<double>(plans) / energy.seconds : 0.0;
  return {{"tech", area.tech},
          {"built_for_dof", area.dof},
          {"word_bits", area.word_bits},
          {"total_mm2", mm2},
          // Compute logic (flip-flop FIFOs and buffers included) vs on-chip SRAM buffers.
          {"compute_mm2", area.compute_um2 * 1e-6},
          {"flipflop_buffers_mm2", area.fifo_um2 * 1e-6},
          {"buffers_mm2", area.buffer_um2 * 1e-6},
          {"compute_share", share(area.compute_um2, area.area_um2)},
          {"buffers_share", share(area.buffer_um2, area.area_um2)},
          {"sram_kb", area.sram_kb},
          {"multipliers", area.multipliers},
          {"adders", area.adders},
          {"comparators", area.comparators},
          {"adders_and_comparators", area.adders + area.comparators},
          {"plans_per_second_per_mm2", mm2 > 0 ? plans_per_second / mm2 : 0.0},
          {"modules", modules}};
}

Json power_json(const EnergyResult& energy, std::int64_t plans) {
  const double total = energy.total_pj();
  auto to_mw = [&](double pj) { return energy.seconds > 0 ? pj * 1e-9 / energy.seconds : 0.0; };
  Json modules = Json::array();
  for (const ModuleEnergy& m : energy.modules) {
    const OperationCounts& o = m.operations;
    modules.push_back({{"name", m.name},
                       {"mw", to_mw(m.total_pj())},
                       {"share", share(m.total_pj(), total)},
                       {"dynamic_mw", to_mw(m.dynamic_pj)},
                       {"clock_mw", to_mw(m.clock_pj)},
                       {"leakage_mw", to_mw(m.leakage_pj)},
                       {"energy_uj", m.total_pj() * 1e-6},
                       {"operations",
                        {{"multiplies", o.multiplies},
                         {"additions", o.additions},
                         {"comparisons", o.comparisons},
                         {"register_bits_written", o.register_bits_written},
                         {"buffer_bits_written", o.buffer_bits_written},
                         {"buffer_bits_read", o.buffer_bits_read},
                         {"lfsr_steps", o.lfsr_steps},
                         {"sram_reads", o.sram_reads},
                         {"sram_writes", o.sram_writes},
                         {"fifo_pushes", o.fifo_pushes},
                         {"fifo_pops", o.fifo_pops}}}});
  }
  const double joules = total * 1e-12;
  return {{"total_mw", to_mw(total)},
          {"dynamic_mw", to_mw(energy.dynamic_pj)},
          {"clock_mw", to_mw(energy.clock_pj)},
          {"leakage_mw", to_mw(energy.leakage_pj)},
          {"simulated_ms", energy.seconds * 1e3},
          {"energy_uj", total * 1e-6},
          {"energy_uj_per_plan", plans > 0 ? total * 1e-6 / static_cast<double>(plans) : 0.0},
          {"plans_per_joule", joules > 0 ? static_cast<double>(plans) / joules : 0.0},
          {"modules", modules}};
}

}  // namespace scalempa
