#include "top/sweep/sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include <yaml-cpp/yaml.h>

#include "models/config/yaml_loader.h"
#include "models/planning/planner.h"
#include "models/util/input_error.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;

// Where a key was given: "FILE:LINE" for a parsed file, the spec's source for one built in code.
using Where = std::function<std::string(const std::string& key)>;

[[noreturn]] void fail(const Where& where, const std::string& key, const std::string& what) {
  throw InputError(where(key) + ": " + key + ": " + what);
}

bool readable_file(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

bool has_axis(const SweepSpec& spec, const char* key) {
  for (const SweepAxis& axis : spec.axes)
    if (axis.key == key) return true;
  return false;
}

void check(const SweepSpec& spec, const Where& where) {
  // An axis `base` gives every point its run config: then the sweep's own is not needed.
  if (spec.base.empty() && !has_axis(spec, kBaseAxis))
    fail(where, "base", "a sweep needs a base run config (or an axis base)");
  if (!spec.base.empty() && !readable_file(spec.base))
    fail(where, "base", "cannot read run config " + quote_value(spec.base));
  if (spec.command != "run" && spec.command != "plan")
    fail(where, "command", quote_value(spec.command) + ": expected run or plan");
  if (!spec.planner.empty()) {
    if (spec.command != "plan") fail(where, "planner", "only with command: plan");
    // The registry's names, so a new planner is sweepable without an edit here.
    const std::vector<std::string> planners = planner_names();
    if (std::find(planners.begin(), planners.end(), spec.planner) == planners.end()) {
      std::string known;
      for (const std::string& n : planners) known += (known.empty() ? "" : ", ") + n;
      fail(where, "planner", quote_value(spec.planner) + ": expected one of " + known);
    }
  }
  if (!spec.tasks.empty() && !readable_file(spec.tasks))
    fail(where, "tasks", "cannot read task file " + quote_value(spec.tasks));
  if (spec.mode != "cross" && spec.mode != "zip")
    fail(where, "mode", quote_value(spec.mode) + ": expected cross or zip");
  if (spec.axes.empty()) fail(where, "axes", "a sweep needs at least one axis");
  std::set<std::string> fixed, seen;
  for (const auto& [key, value] : spec.sets) fixed.insert(key);
  double points = 1;
  for (const SweepAxis& axis : spec.axes) {
    const std::string key = "axes." + axis.key;
    if (axis.key.empty()) fail(where, "axes", "an axis has no key");
    if (!seen.insert(axis.key).second) fail(where, key, "given twice");
    if (fixed.count(axis.key)) fail(where, key, "also fixed under set (give it in one place)");
    if (axis.values.empty()) fail(where, key, "has no values");
    // The file axes' values are files, read here (the keys), checked as the sweep's own.
    for (const std::string& v : axis.values) {
      if (axis.key == kBaseAxis && !readable_file(v))
        fail(where, key, "cannot read run config " + quote_value(v));
      if (axis.key == kTasksAxis && !readable_file(v))
        fail(where, key, "cannot read task file " + quote_value(v));
    }
    if (spec.mode == "zip" && axis.values.size() != spec.axes.front().values.size()) {
      fail(where, key,
           "has " + std::to_string(axis.values.size()) + " values but axes." +
               spec.axes.front().key + " has " + std::to_string(spec.axes.front().values.size()) +
               " (mode zip needs every axis as long as the others)");
    }
    points = spec.mode == "zip" ? static_cast<double>(axis.values.size())
                                : points * static_cast<double>(axis.values.size());
    if (points > kMaxSweepPoints) {
      fail(where, key, "the sweep grows past " + std::to_string(kMaxSweepPoints) + " points here");
    }
  }
}

// A value as --set takes it: a scalar's text, a list or section in YAML flow style.
std::string value_text(const YAML::Node& node, const Where& where, const std::string& key) {
  if (!node.IsDefined() || node.IsNull()) fail(where, key, "a value is empty");
  // An empty text would make an empty --set, which the point would refuse far from this line.
  if (node.IsScalar() && node.Scalar().find_first_not_of(" \t") == std::string::npos)
    fail(where, key, "a value is empty");
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

bool as_integer(const YAML::Node& node, long long* out) {
  try {
    *out = node.as<long long>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

double as_number(const YAML::Node& node, const Where& where, const std::string& key) {
  if (!node.IsDefined() || !node.IsScalar()) fail(where, key, "expected a number");
  try {
    const double v = node.as<double>();
    if (std::isfinite(v)) return v;
  } catch (const YAML::Exception&) {
  }
  fail(where, key, "expected a number, got " + quote_value(node.Scalar()));
}

// {from, to, step}: from, from + step, ... up to and including to.
std::vector<std::string> range_values(const YAML::Node& node, const Where& where,
                                      const std::string& key) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (k != "from" && k != "to" && k != "step")
      fail(where, key + "." + k, "unknown key in a range (expected from, to, step)");
  }
  if (!node["from"]) fail(where, key + ".from", "a range needs from (and to, step)");
  if (!node["to"]) fail(where, key + ".to", "a range needs to");
  const double from = as_number(node["from"], where, key + ".from");
  const double to = as_number(node["to"], where, key + ".to");
  const double step = node["step"] ? as_number(node["step"], where, key + ".step") : 1.0;
  if (step <= 0) fail(where, key + ".step", "must be > 0");
  if (to < from) fail(where, key + ".to", "is below from: the range is empty");
  const double count = std::floor((to - from) / step + 1e-9) + 1;
  if (count > kMaxSweepPoints)
    fail(where, key, "more than " + std::to_string(kMaxSweepPoints) + " values");
  long long ifrom = 0, ito = 0, istep = 1;
  const bool integers = as_integer(node["from"], &ifrom) && as_integer(node["to"], &ito) &&
                        (!node["step"] || as_integer(node["step"], &istep));
  std::vector<std::string> values;
  for (long long i = 0; i < static_cast<long long>(count); ++i) {
    if (integers) {
      values.push_back(std::to_string(ifrom + i * istep));
    } else {
      // Computed from the index, not accumulated, so the values do not drift.
      char text[64];
      std::snprintf(text, sizeof text, "%.12g", from + static_cast<double>(i) * step);
      values.emplace_back(text);
    }
  }
  return values;
}

std::string text_of(const YAML::Node& node, const Where& where, const std::string& key) {
  if (!node.IsScalar() || node.Scalar().empty()) fail(where, key, "expected a text value");
  return node.Scalar();
}

// A path in the sweep file, taken from the file's folder.
std::string beside(const fs::path& folder, const std::string& path) {
  return fs::absolute(folder / path).lexically_normal().string();
}

}  // namespace

SweepSpec parse_sweep_file(const std::string& path) {
  const YAML::Node root = YamlLoader::parse_file(path);
  std::map<std::string, int> lines;
  const Where where = [&](const std::string& key) {
    auto it = lines.find(key);
    if (it == lines.end()) it = lines.find(key.substr(0, key.rfind('.')));
    return it == lines.end() ? path : path + ":" + std::to_string(it->second);
  };
  const auto note = [&](const std::string& key, const YAML::Node& node) {
    if (!node.Mark().is_null()) lines[key] = node.Mark().line + 1;
  };
  const fs::path folder = fs::absolute(path).parent_path();
  SweepSpec spec;
  spec.source = path;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.Scalar();
    const YAML::Node value = it->second;  // a copy: `it->` is a proxy that ends with the statement
    note(key, it->first);
    if (key == "base") {
      spec.base = beside(folder, text_of(value, where, key));
    } else if (key == "command") {
      spec.command = text_of(value, where, key);
    } else if (key == "planner") {
      spec.planner = text_of(value, where, key);
    } else if (key == "tasks") {
      spec.tasks = beside(folder, text_of(value, where, key));
    } else if (key == "mode") {
      spec.mode = text_of(value, where, key);
    } else if (key == "set") {
      if (!value.IsMap()) fail(where, key, "expected a mapping of key.path: value");
      for (auto s = value.begin(); s != value.end(); ++s) {
        const std::string k = "set." + s->first.Scalar();
        note(k, s->first);
        spec.sets.emplace_back(s->first.Scalar(), value_text(s->second, where, k));
      }
    } else if (key == "axes") {
      if (!value.IsMap()) fail(where, key, "expected a mapping of key.path: values");
      for (auto a = value.begin(); a != value.end(); ++a) {
        const std::string k = "axes." + a->first.Scalar();
        note(k, a->first);
        SweepAxis axis{a->first.Scalar(), {}};
        if (a->second.IsSequence()) {
          for (std::size_t i = 0; i < a->second.size(); ++i)
            axis.values.push_back(value_text(a->second[i], where, k));
        } else if (a->second.IsMap()) {
          axis.values = range_values(a->second, where, k);
        } else {
          fail(where, k, "expected a list of values or a range {from, to, step}");
        }
        // The two axes that are files rather than config keys, taken from the file's folder.
        if (axis.key == kBaseAxis || axis.key == kTasksAxis)
          for (std::string& v : axis.values) v = beside(folder, v);
        spec.axes.push_back(std::move(axis));
      }
    } else {
      fail(where, key,
           "unknown key (a sweep file holds base, command, planner, tasks, set, mode, axes)");
    }
  }
  if (spec.base.empty()) lines.erase("base");
  check(spec, where);
  return spec;
}

void check_sweep_spec(const SweepSpec& spec) {
  check(spec, [&](const std::string&) { return spec.source; });
}

}  // namespace scalempa
