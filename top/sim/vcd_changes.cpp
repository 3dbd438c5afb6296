#include "top/sim/vcd_changes.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "models/util/input_error.h"

namespace scalempa {
namespace {

// A value as SystemC writes one: a bit for 1-bit signals, else b<binary> and a space.
std::string value_text(int value, int width, const std::string& id) {
  if (width == 1) return std::to_string(value != 0) + id;
  std::string bits;
  for (unsigned v = static_cast<unsigned>(value); v != 0; v >>= 1)
    bits.insert(0, 1, v & 1 ? '1' : '0');
  return "b" + (bits.empty() ? std::string("0") : bits) + " " + id;
}

}  // namespace

void write_vcd_with_changes(const std::string& in, const std::string& out,
                            const std::vector<VcdSignalChanges>& signals,
                            const std::string& shown_as) {
  std::ifstream src(in);
  if (!src) throw InputError(shown_as + ": cannot read the traced signals back");
  std::ofstream dst(out, std::ios::trunc);
  if (!dst) throw InputError(shown_as + ": cannot open for writing");
  const auto check = [&] {
    if (!dst) throw InputError(shown_as + ": write failed");
  };

  // The header, copied as it is; the scopes give each declared signal its dotted name (below
  // SystemC's own top scope).
  std::map<std::string, std::string> id_of;
  std::vector<std::string> scopes;
  std::string line;
  while (std::getline(src, line)) {
    dst << line << '\n';
    std::istringstream words(line);
    std::string w, kind, name, id, width;
    words >> w;
    if (w == "$scope") {
      words >> kind >> name;
      scopes.push_back(name);
    } else if (w == "$upscope" && !scopes.empty()) {
      scopes.pop_back();
    } else if (w == "$var") {
      words >> kind >> width >> id >> name;
      std::string full;
      for (std::size_t i = 1; i < scopes.size(); ++i) full += scopes[i] + ".";
      id_of[full + name] = id;
    } else if (w == "$enddefinitions") {
      break;
    }
  }
  check();

  // Every change, in time order (then in the order given, so the output is deterministic). A
  // run that ends before its first cycle leaves SystemC's file empty, and this one too.
  struct Change {
    std::int64_t time;
    std::size_t signal;
    int value;
  };
  std::vector<Change> changes;
  std::vector<const std::string*> ids(signals.size());
  for (std::size_t s = 0; s < signals.size() && !id_of.empty(); ++s) {
    const auto it = id_of.find(signals[s].name);
    if (it == id_of.end())
      throw InputError(shown_as + ": signal " + signals[s].name + " was not declared");
    ids[s] = &it->second;
    for (const auto& [time, value] : signals[s].changes) changes.push_back({time, s, value});
  }
  std::stable_sort(changes.begin(), changes.end(),
                   [](const Change& a, const Change& b) { return a.time < b.time; });
  const auto text = [&](const Change& c) {
    return value_text(c.value, signals[c.signal].width, *ids[c.signal]);
  };

  // The body: before each of SystemC's time stamps, the changes due earlier under stamps of
  // their own; right after it, those due at that time.
  std::size_t next = 0;
  const auto emit_before = [&](std::int64_t t) {
    while (next < changes.size() && changes[next].time < t) {
      const std::int64_t at = changes[next].time;
      dst << '#' << at << '\n';
      for (; next < changes.size() && changes[next].time == at; ++next)
        dst << text(changes[next]) << '\n';
    }
  };
  while (std::getline(src, line)) {
    if (line.size() > 1 && line[0] == '#') {
      const std::int64_t t = std::stoll(line.substr(1));
      emit_before(t);
      dst << line << '\n';
      for (; next < changes.size() && changes[next].time == t; ++next)
        dst << text(changes[next]) << '\n';
    } else {
      dst << line << '\n';
    }
    check();
  }
  if (src.bad()) throw InputError(shown_as + ": cannot read the traced signals back");
  emit_before(std::numeric_limits<std::int64_t>::max());
  dst.close();
  check();
}

}  // namespace scalempa
