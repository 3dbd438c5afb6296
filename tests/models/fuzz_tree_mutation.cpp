// Mutations of a config or task set as a tree: delete, rename or duplicate a key, replace a
// value by a raw text, empty or grow a container, or copy another node's value there. Raw texts
// go in as placeholders and replace them after emission, so they reach the parser verbatim.
#include <cctype>
#include <cstdio>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "fuzz_harness.h"

namespace scalempa::fuzz {
namespace {

// Every JSON pointer below `at` in `j`, each parent before its children.
void pointers(const Json& j, const std::string& at, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      std::string key = it.key();
      std::string esc;
      for (char c : key) esc += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
      const std::string p = at + "/" + esc;
      out.push_back(p);
      pointers(it.value(), p, out);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string p = at + "/" + std::to_string(i);
      out.push_back(p);
      pointers(j[i], p, out);
    }
  }
}

}  // namespace

// A number scaled or shifted, as text.
std::string scaled(Rng& rng, double x) {
  static const double factors[] = {0, -1, 1e6, 1e-6, 1e300, 1e-300, 1000, 0.001, 2, 0.5};
  char b[64];
  const int k = static_cast<int>(rng.below(12));
  if (k < 10) {
    std::snprintf(b, sizeof b, "%.17g", x * factors[k]);
  } else {
    std::snprintf(b, sizeof b, "%.17g", x + (k == 10 ? 1 : -1));
  }
  return b;
}

// Picks a path with every group (its first two components) equally likely, so the 27 rows of
// the SRAM table do not crowd out the rest.
std::string pick_spread(Rng& rng, const std::vector<std::string>& paths, char sep) {
  std::map<std::string, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::string& p = paths[i];
    std::size_t cut = p.find(sep, p[0] == sep ? 1 : 0);
    if (cut != std::string::npos) {
      const std::size_t second = p.find(sep, cut + 1);
      cut = second;
    }
    groups[p.substr(0, cut == std::string::npos ? p.size() : cut)].push_back(i);
  }
  auto it = groups.begin();
  std::advance(it, static_cast<long>(rng.below(groups.size())));
  return paths[it->second[rng.below(it->second.size())]];
}

// Applies 1-3 tree mutations to `j` and emits it with `emit`; `raws`: replacement texts.
Mutated mutate_tree(Rng& rng, Json j, const std::vector<std::string>& raws,
                    const std::function<std::string(const Json&)>& emit, bool yaml) {
  std::map<std::string, std::string> placeholders;  // placeholder -> raw
  std::string desc;
  const int ops = 1 + static_cast<int>(rng.below(3));
  for (int op = 0; op < ops; ++op) {
    std::vector<std::string> ptrs;
    pointers(j, "", ptrs);
    if (ptrs.empty()) break;
    const std::string p = pick_spread(rng, ptrs, '/');
    const Json::json_pointer ptr(p);
    const Json::json_pointer parent = ptr.parent_pointer();
    const std::string last = ptr.back();
    Json& node = j[ptr];
    Json& par = j[parent];
    const std::string ph = "ZZRAW" + std::to_string(op) + "ZZ";
    switch (rng.below(8)) {
      case 0: {  // delete
        if (par.is_object()) {
          par.erase(last);
        } else {
          par.erase(par.begin() + static_cast<long>(std::stoul(last)));
        }
        desc += "delete " + p + "; ";
        break;
      }
      case 1: {  // rename a key
        if (!par.is_object()) break;
        static const std::vector<std::string> forms = {
            "x", "UPPER", "", " ", ":", "\xff", "~", "<<", "1", "\"a\\nb\"", "other", "dup"};
        const std::string f = rng.pick(forms);
        std::string raw;
        if (f == "x") {
          raw = last + "x";
        } else if (f == "UPPER") {
          for (char c : last) raw += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        } else if (f == "") {
          raw = yaml ? "\"\"" : "";
        } else if (f == " ") {
          raw = yaml ? "\" " + last + "\"" : " " + last;
        } else if (f == ":") {
          raw = yaml ? "\"" + last + ":\"" : last + ":";
        } else if (f == "\xff") {
          raw = "\xff" + last;
        } else if (f == "other") {
          raw = "format_version";  // a key known elsewhere
        } else if (f == "dup") {
          // A duplicate key: a copy of this entry (or another value) right after it.
          const std::string k2 = "ZZKEY" + std::to_string(op) + "ZZ";
          Json rebuilt = Json::object();
          for (auto it = par.begin(); it != par.end(); ++it) {
            rebuilt[it.key()] = it.value();
            if (it.key() == last) rebuilt[k2] = rng.chance(0.5) ? it.value() : Json(1);
          }
          par = rebuilt;
          placeholders[k2] = last;
          desc += "duplicate key " + p + "; ";
          break;
        } else {
          raw = f;
        }
        const std::string k2 = "ZZKEY" + std::to_string(op) + "ZZ";
        Json rebuilt = Json::object();
        for (auto it = par.begin(); it != par.end(); ++it) {
          rebuilt[it.key() == last ? k2 : it.key()] = it.value();
        }
        par = rebuilt;
        placeholders[k2] = raw;
        desc += "rename " + p + " to '" + printable(raw, 40) + "'; ";
        break;
      }
      case 2:
      case 3:
      case 4: {  // a raw value
        std::string raw = rng.pick(raws);
        if (node.is_number() && rng.chance(0.4)) raw = scaled(rng, node.get<double>());
        node = ph;
        placeholders[ph] = raw;
        desc += "set " + p + " = " + printable(raw, 60) + "; ";
        break;
      }
      case 5: {  // empty container
        const std::string raw = node.is_array() || rng.chance(0.5) ? "[]" : "{}";
        node = ph;
        placeholders[ph] = raw;
        desc += "set " + p + " = " + raw + "; ";
        break;
      }
      case 6: {  // grow a list, or wrap a value in one
        if (node.is_array() && !node.empty()) {
          const int n = rng.chance(0.5) ? 1 : 200;
          const Json item = node[rng.below(node.size())];
          for (int k = 0; k < n; ++k) node.push_back(item);
          desc += "append " + std::to_string(n) + " copies in " + p + "; ";
        } else {
          node = Json::array({node});
          desc += "wrap " + p + " in a list; ";
        }
        break;
      }
      default: {  // a value of another node's type
        std::vector<std::string> ps;
        pointers(j, "", ps);
        const std::string q = rng.pick(ps);
        const Json other = j[Json::json_pointer(q)];
        j[ptr] = other;
        desc += "set " + p + " = value of " + q + "; ";
        break;
      }
    }
  }
  if (!yaml) {  // JSON keys are quoted
    for (auto& [ph, raw] : placeholders) {
      if (ph.rfind("ZZKEY", 0) == 0 && (raw.empty() || raw[0] != '"')) raw = "\"" + raw + "\"";
    }
  }
  std::string text = emit(j);
  for (const auto& [ph, raw] : placeholders) {
    // YAML plain or JSON-quoted placeholder.
    for (const std::string& form : {"\"" + ph + "\"", ph}) {
      std::size_t at;
      while ((at = text.find(form)) != std::string::npos) text.replace(at, form.size(), raw);
    }
  }
  return {text, desc};
}

}  // namespace scalempa::fuzz
