#pragma once
// A technology table (configs/tech/NAME.yaml) in the spirit of Accelergy's energy and area
// reference tables: per primitive the energy of each action (pJ), the area of one instance
// (um^2) and its leakage (uW), and an SRAM table by macro capacity and width. The table is named
// by architecture.tech (default "28nm") and loaded through the config visitors like the robot
// and the architecture.
//
// Nothing has a default: every figure must be in the file (an entry left out is a load error
// naming the key), every row carries a `source` (the public figure it comes from, or
// "assumption", and what calibration changed), and an SRAM macro outside the table is an error,
// never an extrapolation.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "models/config/visitor.h"

namespace scalempa {

inline constexpr double kUnsetFigure = std::numeric_limits<double>::quiet_NaN();
inline constexpr const char* kDefaultTech = "28nm";

// Upper bounds of the figures, generous by orders of magnitude for any CMOS node, that keep every
// product of a figure and an activity count finite.
inline Range energy_range() {
  return between(0, 1e6);
}  // pJ per action (1 uJ)
inline Range area_range() {
  return between(0, 1e12);
}  // um^2 (1 m^2)
inline Range leakage_range() {
  return between(0, 1e9);
}  // uW (1 kW)

// False for a figure the file left out.
inline bool given(double figure) {
  return !std::isnan(figure);
}

// A combinational primitive (16-bit multiplier, adder, comparator): one action, an operation.
struct LogicPrimitive {
  double energy_pj = kUnsetFigure;   // per operation
  double area_um2 = kUnsetFigure;    // per instance
  double leakage_uw = kUnsetFigure;  // per instance
  std::string source;

  bool complete() const;
  template <class V>
  void visit(V& v) {
    v.number("energy_pj", energy_pj, energy_range(), "energy per operation (pJ)");
    v.number("area_um2", area_um2, area_range(), "area per instance (um^2)");
    v.number("leakage_uw", leakage_uw, leakage_range(), "leakage per instance (uW)");
    v.text("source", source, {}, "where the figures come from");
    v.check(given(energy_pj), "energy_pj", "missing (a technology table has no defaults)");
    v.check(given(area_um2), "area_um2", "missing (a technology table has no defaults)");
    v.check(given(leakage_uw), "leakage_uw", "missing (a technology table has no defaults)");
    v.check(!source.empty(), "source", "missing: say where the figures come from, or 'assumption'");
  }
};

// A sequential primitive: a register bit, a FIFO (or buffer) bit, a 16-bit LFSR. Written, read,
// and clocked every cycle (the design has no clock gating).
struct SequentialPrimitive {
  double write_pj = kUnsetFigure;    // per write (register, FIFO push: per bit; LFSR: per step)
  double read_pj = kUnsetFigure;     // per read (FIFO pop: per bit; 0 where reads are free)
  double clock_pj = kUnsetFigure;    // per clock cycle (per bit; LFSR: per instance)
  double area_um2 = kUnsetFigure;    // per bit (LFSR: per instance)
  double leakage_uw = kUnsetFigure;  // per bit (LFSR: per instance)
  std::string source;

  bool complete() const;
  template <class V>
  void visit(V& v) {
    v.number("write_pj", write_pj, energy_range(), "energy per write / push / LFSR step (pJ)");
    v.number("read_pj", read_pj, energy_range(), "energy per read / pop (pJ)");
    v.number("clock_pj", clock_pj, energy_range(), "clock energy per cycle (pJ)");
    v.number("area_um2", area_um2, area_range(), "area (um^2)");
    v.number("leakage_uw", leakage_uw, leakage_range(), "leakage (uW)");
    v.text("source", source, {}, "where the figures come from");
    const char* none = "missing (a technology table has no defaults)";
    v.check(given(write_pj), "write_pj", none);
    v.check(given(read_pj), "read_pj", none);
    v.check(given(clock_pj), "clock_pj", none);
    v.check(given(area_um2), "area_um2", none);
    v.check(given(leakage_uw), "leakage_uw", none);
    v.check(!source.empty(), "source", "missing: say where the figures come from, or 'assumption'");
  }
};

// One SRAM macro of the table: `capacity_kb` KB of `width_bits`-bit words.
struct SramRow {
  double capacity_kb = kUnsetFigure;
  double width_bits = kUnsetFigure;
  double read_pj = kUnsetFigure;  // per access of one word
  double write_pj = kUnsetFigure;
  double leakage_uw = kUnsetFigure;  // per macro
  double area_um2 = kUnsetFigure;    // per macro
  std::string source;

  template <class V>
  void visit(V& v) {
    v.number("capacity_kb", capacity_kb, {0, 1e6, false}, "macro capacity (KB)");
    v.number("width_bits", width_bits, between(1, 4096), "word width (bits)");
    v.number("read_pj", read_pj, energy_range(), "energy per read (pJ)");
    v.number("write_pj", write_pj, energy_range(), "energy per write (pJ)");
    v.number("leakage_uw", leakage_uw, leakage_range(), "leakage per macro (uW)");
    v.number("area_um2", area_um2, area_range(), "area per macro (um^2)");
    v.text("source", source, {}, "where the figures come from");
    const char* none = "missing (a technology table has no defaults)";
    v.check(given(capacity_kb), "capacity_kb", none);
    v.check(given(width_bits), "width_bits", none);
    v.check(given(read_pj), "read_pj", none);
    v.check(given(write_pj), "write_pj", none);
    v.check(given(leakage_uw), "leakage_uw", none);
    v.check(given(area_um2), "area_um2", none);
    v.check(!source.empty(), "source", "missing: say where the figures come from, or 'assumption'");
  }
};

// How a memory is cut into macros: words wider than max_width_bits take several macros side by
// side (all read together), and columns larger than max_macro_kb are split into rows of macros
// (one row answers an access).
struct SramOrganisation {
  double max_width_bits = kUnsetFigure;
  double max_macro_kb = kUnsetFigure;
  std::string source;

  template <class V>
  void visit(V& v) {
    v.number("max_width_bits", max_width_bits, between(1, 4096), "widest macro word (bits)");
    v.number("max_macro_kb", max_macro_kb, between(0.0625, 1e6), "largest macro (KB)");
    v.text("source", source, {}, "where the limits come from");
    const char* none = "missing (a technology table has no defaults)";
    v.check(given(max_width_bits), "max_width_bits", none);
    v.check(!given(max_width_bits) || max_width_bits == std::floor(max_width_bits),
            "max_width_bits", "expected a whole number of bits");
    v.check(given(max_macro_kb), "max_macro_kb", none);
    v.check(!source.empty(), "source", "missing: say where the limits come from, or 'assumption'");
  }
};

// A multi-ported macro's figures against the table's single-port rows, at `ports` ports (every
// port reads and writes). Between two rows of the list a port count is interpolated linearly;
// beyond the last it is an error.
struct SramPortRow {
  double ports = kUnsetFigure;
  double area = kUnsetFigure;  // factor on a macro's area
  double read = kUnsetFigure;  // on its energy per read
  double write = kUnsetFigure;
  double leakage = kUnsetFigure;
  std::string source;

  template <class V>
  void visit(V& v) {
    v.number("ports", ports, between(1, 4096), "ports of the macro");
    v.number("area", area, between(0, 1e6), "area against the single-port macro");
    v.number("read", read, between(0, 1e6), "read energy against the single-port macro");
    v.number("write", write, between(0, 1e6), "write energy against the single-port macro");
    v.number("leakage", leakage, between(0, 1e6), "leakage against the single-port macro");
    v.text("source", source, {}, "where the factors come from");
    const char* none = "missing (a technology table has no defaults)";
    v.check(given(ports), "ports", none);
    v.check(!given(ports) || ports == std::floor(ports), "ports", "expected a whole number");
    v.check(given(area), "area", none);
    v.check(given(read), "read", none);
    v.check(given(write), "write", none);
    v.check(given(leakage), "leakage", none);
    v.check(!source.empty(), "source", "missing: say where the factors come from, or 'assumption'");
  }
};

struct TechTable {
  std::string name;  // empty: not loaded
  double node_nm = kUnsetFigure;
  double voltage = kUnsetFigure;
  double clock_mhz = kUnsetFigure;  // the clock the figures were characterised at
  LogicPrimitive multiplier16, adder16, comparator16;
  // One bit of a 2:1 multiplexer (or one gate of a decoder or arbiter): the select logic of
  // memories tiled from several macros or banks.
  LogicPrimitive mux2_bit;
  // One byte moved between a cached memory and its off-chip backing store (energy per byte; no
  // area or leakage on this chip): the DRAM access and its interface.
  LogicPrimitive offchip_byte;
  SequentialPrimitive register_bit, fifo_bit, lfsr16;
  SramOrganisation sram_macro;
  std::vector<SramRow> sram;  // single-port macros
  std::vector<SramPortRow> sram_ports;

  bool loaded() const { return !name.empty(); }

  template <class V>
  void visit(V& v) {
    v.text("name", name, {}, "technology table name");
    v.check(!name.empty(), "name",
            "a technology table needs a name (to override entries of the default table, name it "
            "first: architecture.tech: 28nm)");
    v.number("node_nm", node_nm, {0, 1e4, false}, "process node (nm)");
    v.number("voltage", voltage, {0, 100, false}, "supply voltage (V)");
    v.number("clock_mhz", clock_mhz, {0, 1e5, false}, "clock the figures assume (MHz)");
    const char* none = "missing (a technology table has no defaults)";
    v.check(given(node_nm), "node_nm", none);
    v.check(given(voltage), "voltage", none);
    v.check(given(clock_mhz), "clock_mhz", none);
    v.section("multiplier16", multiplier16);
    v.section("adder16", adder16);
    v.section("comparator16", comparator16);
    v.section("mux2_bit", mux2_bit);
    // Optional, and not written into a resolved config (so reports of designs without a cached
    // memory stay as they were): a cached memory's energy needs it (power_model.cpp says so).
    if (v.every_variant_section()) v.section("offchip_byte", offchip_byte);
    v.section("register_bit", register_bit);
    v.section("fifo_bit", fifo_bit);
    v.section("lfsr16", lfsr16);
    v.section("sram_macro", sram_macro);
    v.list("sram", sram);
    v.list("sram_ports", sram_ports);
    const char* absent = "missing: the table has no entry for this primitive";
    v.check(multiplier16.complete(), "multiplier16", absent);
    v.check(adder16.complete(), "adder16", absent);
    v.check(comparator16.complete(), "comparator16", absent);
    v.check(mux2_bit.complete(), "mux2_bit", absent);
    v.check(!given(offchip_byte.energy_pj) || offchip_byte.complete(), "offchip_byte", absent);
    v.check(register_bit.complete(), "register_bit", absent);
    v.check(fifo_bit.complete(), "fifo_bit", absent);
    v.check(lfsr16.complete(), "lfsr16", absent);
    v.check(given(sram_macro.max_width_bits), "sram_macro", absent);
    v.check(!sram.empty(), "sram", "missing: the table has no SRAM rows");
    v.check(distinct_sram_rows(), "sram", "two rows have the same capacity and width");
    v.check(single_port_row(), "sram_ports",
            "missing: the table needs a row for 1 port with every factor 1 (the sram rows are "
            "single-port macros)");
    v.check(distinct_port_rows(), "sram_ports", "two rows have the same port count");
  }

  bool distinct_sram_rows() const;
  bool single_port_row() const;
  bool distinct_port_rows() const;
};

// The figures of one SRAM macro of `capacity_kb` KB and `width_bits`-bit words, interpolated
// linearly between the table's rows (in capacity among the rows of a width, then between the two
// nearest widths). Throws InputError outside the table or where a width has no rows around the
// capacity.
struct SramFigures {
  double read_pj = 0;
  double write_pj = 0;
  double leakage_uw = 0;
  double area_um2 = 0;
};
SramFigures sram_figures(const TechTable& table, double capacity_kb, double width_bits);

// The factors of a `ports`-port macro against the single-port rows, interpolated linearly in the
// port count between the rows of sram_ports. Throws InputError beyond the list.
struct SramPortFactors {
  double area = 1, read = 1, write = 1, leakage = 1;
};
SramPortFactors sram_port_factors(const TechTable& table, int ports);

}  // namespace scalempa
