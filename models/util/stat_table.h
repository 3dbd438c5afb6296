#pragma once
// Statistics declared once. A statistics struct (PlanStats, FifoStats, ...) holds the counters the
// code counts into; its StatTable declares each statistic once: its name, unit, merge rule, the
// member (or the function of the struct) that holds it, what it means, and where it is shown.
// From the table come, generically: merging two structs (over tasks, over units of a kind), the
// report's JSON object (in table order, a statistic that did not run left out), the CSV table
// (one column per statistic, the unit in its header) and the text summary lines (templates that
// name statistics, rendered from the report's JSON).
//
// A new statistic is a member the code counts into plus one row of its struct's table.
#include <cstdint>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/planning/distribution.h"

namespace scalempa {

// How two values of a statistic combine (over tasks, over instances).
enum class StatMerge {
  kSum,           // counts: added
  kMax,           // peaks and sizes: the larger
  kDistribution,  // an IntDistribution or RealDistribution: samples pooled
  kAttribute,     // a property of the instance (name, depth, ports): kept, not combined
  kDerived,       // computed from other statistics of the struct (a rate): never stored
};

// Where a statistic is shown. kCsvOnly: a counter the JSON shows only through a derived rate
// (nn_hits in grid_hit_rate); kJsonOnly: a value without one CSV cell (a nested object).
enum class StatShown { kEverywhere, kJsonOnly, kCsvOnly };

// A distribution in the JSON: its summary (count, mean, p50, p90, p99, max) or only its mean.
// The CSV has its mean and p99 either way.
enum class StatForm { kSummary, kMean };

template <class S>
struct StatDecl {
  using Json = nlohmann::ordered_json;
  using Value = std::variant<std::string S::*, int S::*, std::int64_t S::*, double S::*,
                             IntDistribution S::*, RealDistribution S::*,
                             std::int64_t (*)(const S&), double (*)(const S&), Json (*)(const S&)>;

  StatDecl(std::string name_, std::string unit_, StatMerge merge_, Value value_,
           std::string description_)
      : name(std::move(name_)),
        unit(std::move(unit_)),
        merge(merge_),
        value(value_),
        description(std::move(description_)) {}

  // Reported only when `ran(stats)` holds (the MBR-tree's counts, --nn-check's): the JSON leaves
  // it out, the CSV cell is empty, a text line naming it is not printed.
  StatDecl when(bool (*ran)(const S&)) const {
    StatDecl d = *this;
    d.reported = ran;
    return d;
  }
  // The JSON key is `key` inside the object `group` of the statistics' object (memory_kb.hashed).
  StatDecl in_group(std::string group_, std::string key_) const {
    StatDecl d = *this;
    d.group = std::move(group_);
    d.key = std::move(key_);
    return d;
  }
  StatDecl shown(StatShown where_) const {
    StatDecl d = *this;
    d.where = where_;
    return d;
  }
  StatDecl as(StatForm form_) const {
    StatDecl d = *this;
    d.form = form_;
    return d;
  }

  bool in_json() const { return where != StatShown::kCsvOnly; }
  bool in_csv() const { return where != StatShown::kJsonOnly; }
  bool ran(const S& s) const { return reported == nullptr || reported(s); }
  const std::string& json_key() const { return key.empty() ? name : key; }
  // The JSON path inside the statistics' object: {group, key} or {name}.
  std::vector<std::string> path() const {
    if (group.empty()) return {json_key()};
    return {group, json_key()};
  }
  bool is_distribution() const {
    return std::holds_alternative<IntDistribution S::*>(value) ||
           std::holds_alternative<RealDistribution S::*>(value);
  }

  // The value as the JSON shows it.
  Json json(const S& s) const {
    return std::visit(
        [&](auto v) -> Json {
          using V = decltype(v);
          if constexpr (std::is_member_object_pointer_v<V>) {
            const auto& x = s.*v;
            using X = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<X, IntDistribution> ||
                          std::is_same_v<X, RealDistribution>) {
              return form == StatForm::kMean ? Json(x.mean()) : x.summary();
            } else {
              return Json(x);
            }
          } else {
            return Json(v(s));
          }
        },
        value);
  }
  // A number for a reader in code (a distribution's mean); throws for a string or an object.
  double number(const S& s) const {
    const Json j = json(s);
    if (j.is_number()) return j.get<double>();
    if (j.is_object() && j.contains("mean")) return j["mean"].template get<double>();
    throw std::logic_error("statistic " + name + " is not a number");
  }

  std::string name;  // its name: the CSV column, the text templates' {name}, the JSON key
  std::string unit;  // what it counts (cycles, SAT tests, KB, ratio, ...); empty for a name
  StatMerge merge;
  Value value;
  std::string description;
  bool (*reported)(const S&) = nullptr;
  std::string group, key;  // see in_group
  StatShown where = StatShown::kEverywhere;
  StatForm form = StatForm::kSummary;
};

template <class S>
class StatTable {
 public:
  using Json = nlohmann::ordered_json;
  // Throws std::logic_error for a declaration whose merge rule does not fit its value, or a
  // name declared twice (a table is built once, on first use, so any test that uses it fails).
  explicit StatTable(std::vector<StatDecl<S>> decls) : decls_(std::move(decls)) {
    for (std::size_t i = 0; i < decls_.size(); ++i) {
      const StatDecl<S>& d = decls_[i];
      for (std::size_t k = 0; k < i; ++k)
        if (decls_[k].name == d.name) fail(d, "is declared twice");
      const std::size_t v = d.value.index();
      const bool number_member = v == 1 || v == 2 || v == 3;
      const bool derived = v >= 6;
      switch (d.merge) {
        case StatMerge::kSum:
        case StatMerge::kMax:
          if (!number_member) fail(d, "sums or maxima need a number member");
          break;
        case StatMerge::kDistribution:
          if (!d.is_distribution()) fail(d, "a distribution merge needs a distribution member");
          break;
        case StatMerge::kAttribute:
          if (derived) fail(d, "an attribute needs a member");
          break;
        case StatMerge::kDerived:
          if (!derived) fail(d, "a derived statistic needs a function");
          break;
      }
      if (v == 8 && d.in_csv()) fail(d, "a JSON-valued statistic must be StatShown::kJsonOnly");
    }
  }

  const std::vector<StatDecl<S>>& decls() const { return decls_; }
  // The declaration named `name`; throws std::logic_error if none is (a reader's typo).
  const StatDecl<S>& at(const std::string& name) const {
    for (const StatDecl<S>& d : decls_)
      if (d.name == name) return d;
    throw std::logic_error("no statistic named " + name + " is declared");
  }
  // The declaration of member `m` (typed: a reader names the member, not a string).
  template <class M>
  const StatDecl<S>& of(M S::*m) const {
    for (const StatDecl<S>& d : decls_) {
      if (const auto* p = std::get_if<M S::*>(&d.value); p && *p == m) return d;
    }
    throw std::logic_error("a member of the statistics is not declared");
  }

  // `into` combined with `from`, statistic by statistic, by each one's rule.
  void merge(S& into, const S& from) const {
    for (const StatDecl<S>& d : decls_) {
      std::visit(
          [&](auto v) {
            using V = decltype(v);
            if constexpr (std::is_member_object_pointer_v<V>) {
              auto& a = into.*v;
              const auto& b = from.*v;
              using X = std::decay_t<decltype(a)>;
              if constexpr (std::is_same_v<X, IntDistribution> ||
                            std::is_same_v<X, RealDistribution>) {
                a.merge(b);
              } else if constexpr (std::is_arithmetic_v<X>) {
                if (d.merge == StatMerge::kSum) a += b;
                if (d.merge == StatMerge::kMax && b > a) a = b;
              }
            }
          },
          d.value);
    }
  }

  // The JSON object: every statistic shown in JSON that ran, in table order.
  Json to_json(const S& s) const {
    Json j = Json::object();
    for (const StatDecl<S>& d : decls_) {
      if (!d.in_json() || !d.ran(s)) continue;
      if (d.group.empty())
        j[d.json_key()] = d.json(s);
      else
        j[d.group][d.json_key()] = d.json(s);
    }
    return j;
  }

  // The CSV header: `labels` first, then a column per statistic (distributions: NAME_mean and
  // NAME_p99), each with its unit: "full_stall_cycles (cycles)".
  std::string csv_header(const std::vector<std::string>& labels = {}) const {
    std::vector<std::string> cells = labels;
    for (const StatDecl<S>& d : decls_) {
      if (!d.in_csv()) continue;
      const std::string unit = d.unit.empty() ? "" : " (" + d.unit + ")";
      if (d.is_distribution()) {
        cells.push_back(d.name + "_mean" + unit);
        cells.push_back(d.name + "_p99" + unit);
      } else {
        cells.push_back(d.name + unit);
      }
    }
    return csv_line(cells);
  }
  // One CSV row: `labels` first, then the statistics (empty where one did not run).
  std::string csv_row(const S& s, const std::vector<std::string>& labels = {}) const {
    std::vector<std::string> cells = labels;
    for (const StatDecl<S>& d : decls_) {
      if (!d.in_csv()) continue;
      const bool ran = d.ran(s);
      const Json j = ran ? d.json(s) : Json();
      if (d.is_distribution()) {
        double mean = 0, p99 = 0;
        std::visit(
            [&](auto v) {
              using V = decltype(v);
              if constexpr (std::is_member_object_pointer_v<V>) {
                using X = std::decay_t<decltype(s.*v)>;
                if constexpr (std::is_same_v<X, IntDistribution> ||
                              std::is_same_v<X, RealDistribution>) {
                  mean = (s.*v).mean();
                  p99 = static_cast<double>((s.*v).quantile(0.99));
                }
              }
            },
            d.value);
        cells.push_back(ran ? Json(mean).dump() : "");
        cells.push_back(ran ? Json(p99).dump() : "");
      } else {
        cells.push_back(!ran ? "" : j.is_string() ? j.template get<std::string>() : j.dump());
      }
    }
    return csv_line(cells);
  }

  // A text line from `line`, where "{name}" is the statistic's value (and "{name:field}" a
  // field of its JSON, a distribution's "mean" or "p99"), read from `section`, the statistics'
  // JSON object; an integer prints as one, a real in `o`'s format. Returns false and writes
  // nothing when a statistic named is missing from `section` (it did not run).
  bool write_text(std::ostream& o, const std::string& line, const Json& section) const {
    std::vector<std::pair<std::string, const Json*>> parts;  // literal text, then a value
    std::size_t at_char = 0;
    while (at_char < line.size()) {
      const std::size_t open = line.find('{', at_char);
      if (open == std::string::npos) {
        parts.emplace_back(line.substr(at_char), nullptr);
        break;
      }
      const std::size_t close = line.find('}', open);
      if (close == std::string::npos) throw std::logic_error("unclosed { in text line: " + line);
      std::string ref = line.substr(open + 1, close - open - 1), field;
      if (const std::size_t colon = ref.find(':'); colon != std::string::npos) {
        field = ref.substr(colon + 1);
        ref = ref.substr(0, colon);
      }
      const StatDecl<S>& d = at(ref);
      if (!d.in_json()) throw std::logic_error("statistic " + ref + " is not in the JSON");
      const Json* v = &section;
      for (const std::string& k : d.path()) {
        if (!v->is_object() || !v->contains(k)) return false;
        v = &(*v)[k];
      }
      if (!field.empty()) {
        if (!v->is_object() || !v->contains(field))
          throw std::logic_error("statistic " + ref + " has no field " + field);
        v = &(*v)[field];
      }
      parts.emplace_back(line.substr(at_char, open - at_char), v);
      at_char = close + 1;
    }
    for (const auto& [text, v] : parts) {
      o << text;
      if (v == nullptr) continue;
      if (v->is_number_integer())
        o << v->template get<long long>();
      else
        o << v->template get<double>();
    }
    o << "\n";
    return true;
  }

 private:
  [[noreturn]] static void fail(const StatDecl<S>& d, const std::string& problem) {
    throw std::logic_error("statistic " + d.name + ": " + problem);
  }
  static std::string csv_line(const std::vector<std::string>& cells) {
    std::string out;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i) out += ',';
      const std::string& c = cells[i];
      if (c.find_first_of(",\"\n") == std::string::npos) {
        out += c;
      } else {
        out += '"';
        for (char ch : c) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        out += '"';
      }
    }
    return out + "\n";
  }

  std::vector<StatDecl<S>> decls_;
};

}  // namespace scalempa
