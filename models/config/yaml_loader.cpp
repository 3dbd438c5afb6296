#include "models/config/yaml_loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

#include "models/config/moved_keys.h"
#include "models/config/yaml_bounds.h"
#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "models/util/utf8.h"

namespace scalempa {

std::string Range::describe() const {
  std::ostringstream s;
  const bool lo = std::isfinite(min);
  const bool hi = std::isfinite(max);
  if (lo && hi) {
    s << (min_inclusive ? "[" : "(") << min << ", " << max << "]";
  } else if (lo) {
    s << (min_inclusive ? ">= " : "> ") << min;
  } else if (hi) {
    s << "<= " << max;
  } else {
    s << "any value";
  }
  return s.str();
}

namespace {

// How an override is named in an error line: the value cut short, so a long one stays readable.
std::string set_source(const std::string& key, const std::string& value) {
  return "--set " + cut_value(key) + "=" + cut_value(value);
}

}  // namespace

void add_override(Overrides& overrides, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + cut_value(assignment) + ": expected KEY.PATH=VALUE");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  const std::string source = set_source(key, value);
  for (const char c : key) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '.' || c == '_' || c == '-')) {
      throw InputError(source + ": " + cut_value(key) +
                       ": a key path holds only letters, digits, '_', '-' and '.'");
    }
  }
  // An empty value would parse as YAML null, which every key reads as "not given": the --set
  // would be silently dropped and the default used.
  if (value.find_first_not_of(" \t") == std::string::npos) {
    throw InputError(source + ": " + cut_value(key) +
                     ": empty value (leave the --set out to keep the default)");
  }
  if (invalid_utf8_at(value) != std::string::npos)
    throw InputError(source + ": " + cut_value(key) + ": the value is not UTF-8 text");
  if (!overrides.emplace(key, value).second) {
    throw InputError(source + ": " + cut_value(key) + ": set twice on the command line");
  }
}

namespace {

// Every map in `node` (recursively) must have distinct keys: yaml-cpp keeps both and lookups see
// only the first, so a second value would be silently ignored.
void check_duplicate_keys(const YAML::Node& node, const std::string& source,
                          const std::string& path) {
  if (node.IsMap()) {
    std::map<std::string, int> first_line;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string k = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
      const std::string child = path.empty() ? k : path + "." + k;
      const int line = it->first.Mark().line + 1;
      const auto [pos, fresh] = first_line.emplace(k, line);
      if (!fresh) {
        const bool lines = source.rfind("--set ", 0) != 0;
        throw InputError(
            source + (lines ? ":" + std::to_string(line) : "") + ": " + child + ": duplicate key" +
            (lines ? " (first given at line " + std::to_string(pos->second) + ")" : ""));
      }
      check_duplicate_keys(it->second, source, child);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      check_duplicate_keys(node[i], source, path + "." + std::to_string(i));
  }
}

// True if `s` is well-formed UTF-8 without control characters (a name must print on one line).
bool printable_utf8(const std::string& s) {
  return one_line(s) == s;
}

}  // namespace

YAML::Node YamlLoader::parse_file(const std::string& file) {
  if (!is_regular_file_quiet(file)) throw InputError(file + ": cannot read: no such file");
  try {
    YAML::Node root = load_yaml_bounded(read_file(file), file, true);
    if (root.IsNull()) return YAML::Node(YAML::NodeType::Map);
    check_duplicate_keys(root, file, "");
    if (!root.IsMap()) {
      throw InputError(file + ":" + std::to_string(root.Mark().line + 1) +
                       ": expected a mapping of keys at the top level");
    }
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError(file + ": malformed YAML: " + e.msg);
  }
}

YamlLoader::YamlLoader(std::string file, YAML::Node root, std::string data_dir,
                       const Overrides* overrides)
    : data_dir_(std::move(data_dir)), overrides_(overrides), origins_(file) {
  stack_.push_back({std::move(root), "", std::move(file), {}});
}

void YamlLoader::note_origin(const YAML::Node& node, const std::string& source,
                             const std::string& path) {
  std::string where = source;
  if (source.rfind("--set ", 0) != 0 && node.IsDefined() && !node.Mark().is_null())
    where += ":" + std::to_string(node.Mark().line + 1);
  origins_.record(path, where);
}

std::string YamlLoader::child_path(const std::string& key) const {
  const std::string& parent = stack_.back().path;
  return parent.empty() ? key : parent + "." + key;
}

YAML::Node YamlLoader::lookup(const char* key, std::string* source) {
  Frame& f = stack_.back();
  f.seen.emplace_back(key);
  const std::string path = child_path(key);
  if (overrides_) {
    auto it = overrides_->find(path);
    if (it != overrides_->end()) {
      used_overrides_.push_back(path);
      *source = set_source(it->first, it->second);
      YAML::Node value;
      try {
        value = load_yaml_bounded(it->second, *source + ": " + path, false);
      } catch (const YAML::Exception& e) {
        throw InputError(*source + ": " + path + ": malformed value: " + e.msg);
      }
      // A null (~, null) would leave the key at its default while the command line says otherwise.
      if (value.IsNull()) {
        throw InputError(*source + ": " + path +
                         ": the value is null (leave the --set out to keep the default)");
      }
      check_duplicate_keys(value, *source, path);
      return value;
    }
  }
  *source = f.file;
  if (!f.node.IsMap()) return YAML::Node();
  for (auto it = f.node.begin(); it != f.node.end(); ++it) {
    if (it->first.Scalar() == key) return it->second;
  }
  return YAML::Node();
}

void YamlLoader::fail(const YAML::Node& node, const std::string& source, const std::string& path,
                      const std::string& what) const {
  std::string where = source;
  if (source.rfind("--set ", 0) != 0 && node.IsDefined() && !node.Mark().is_null()) {
    where += ":" + std::to_string(node.Mark().line + 1);
  }
  throw KeyCheckError(where, path, what);
}

InputError YamlLoader::KeyCheckError::blamed_on(const std::string& key,
                                                const std::string& value) const {
  return InputError(set_source(key, value) + ": " + path_ + ": " + what_ + " (with " + path_ +
                    " as given at " + where_ + ")");
}

namespace {

std::string quoted(const YAML::Node& node) {
  if (node.IsScalar()) return quote_value(node.Scalar());
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a section";
  return "nothing";
}

bool parse_number(const YAML::Node& node, double* out) {
  if (!node.IsScalar()) return false;
  try {
    *out = node.as<double>();
    return std::isfinite(*out);
  } catch (const YAML::Exception&) {
    return false;
  }
}

}  // namespace

void YamlLoader::number(const char* key, double& value, Range range, const char*) {
  std::string source;
  const YAML::Node node = lookup(key, &source);
  if (!node.IsDefined() || node.IsNull()) return;
  const std::string path = child_path(key);
  double v = 0;
  if (!parse_number(node, &v)) fail(node, source, path, "expected a number, got " + quoted(node));
  if (!range.contains(v)) {
    fail(node, source, path,
         "value " + cut_value(node.Scalar()) + " is out of range (" + range.describe() + ")");
  }
  value = v;
  note_origin(node, source, path);
}

void YamlLoader::integer(const char* key, std::int64_t& value, Range range, const char*) {
  std::string source;
  const YAML::Node node = lookup(key, &source);
  if (!node.IsDefined() || node.IsNull()) return;
  const std::string path = child_path(key);
  double v = 0;
  if (!parse_number(node, &v) || v != std::floor(v) || std::abs(v) > 9.0e15) {
    fail(node, source, path, "expected a whole number, got " + quoted(node));
  }
  if (!range.contains(v)) {
    fail(node, source, path,
         "value " + cut_value(node.Scalar()) + " is out of range (" + range.describe() + ")");
  }
  value = static_cast<std::int64_t>(v);
  note_origin(node, source, path);
}

void YamlLoader::flag(const char* key, bool& value, const char*) {
  std::string source;
  const YAML::Node node = lookup(key, &source);
  if (!node.IsDefined() || node.IsNull()) return;
  try {
    if (!node.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "");
    value = node.as<bool>();
  } catch (const YAML::Exception&) {
    fail(node, source, child_path(key), "expected true or false, got " + quoted(node));
  }
  note_origin(node, source, child_path(key));
}

void YamlLoader::text(const char* key, std::string& value, const std::vector<std::string>& choices,
                      const char*) {
  std::string source;
  const YAML::Node node = lookup(key, &source);
  if (!node.IsDefined() || node.IsNull()) return;
  const std::string path = child_path(key);
  if (!node.IsScalar()) fail(node, source, path, "expected a name, got " + quoted(node));
  const std::string v = node.Scalar();
  if (!printable_utf8(v) || v.size() > 4096) {
    fail(node, source, path, "expected a name of printable UTF-8 text (at most 4096 bytes)");
  }
  if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end()) {
    std::string known;
    for (const auto& c : choices) known += (known.empty() ? "" : ", ") + c;
    fail(node, source, path,
         "unknown value " + quote_value(v) + " (expected one of: " + known + ")");
  }
  value = v;
  note_origin(node, source, path);
}

void YamlLoader::numbers(const char* key, std::vector<double>& value, int size, Range range,
                         const char*) {
  std::string source;
  const YAML::Node node = lookup(key, &source);
  if (!node.IsDefined() || node.IsNull()) return;
  const std::string path = child_path(key);
  if (!node.IsSequence())
    fail(node, source, path, "expected a list of numbers, got " + quoted(node));
  if (size >= 0 && static_cast<int>(node.size()) != size) {
    fail(node, source, path,
         "expected " + std::to_string(size) + " numbers, got " + std::to_string(node.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    double v = 0;
    const std::string item = path + "." + std::to_string(i);
    if (!parse_number(node[i], &v))
      fail(node[i], source, item, "expected a number, got " + quoted(node[i]));
    if (!range.contains(v)) {
      fail(node[i], source, item,
           "value " + cut_value(node[i].Scalar()) + " is out of range (" + range.describe() + ")");
    }
    out.push_back(v);
  }
  value = std::move(out);
  note_origin(node, source, path);
}

bool YamlLoader::begin_section(const char* key, const char* ref_dir) {
  std::string source;
  YAML::Node node = lookup(key, &source);
  const std::string path = child_path(key);
  // A section given inline by --set is blamed on the --set, not on the file it replaced.
  std::string file = source.rfind("--set ", 0) == 0 ? source : stack_.back().file;
  if (!node.IsDefined() || node.IsNull()) {
    // An absent section is left at its defaults, unless an override reaches into it.
    bool overridden = false;
    if (overrides_) {
      for (const auto& [k, v] : *overrides_) overridden |= k.rfind(path + ".", 0) == 0;
    }
    if (!overridden) return false;
    node.reset(YAML::Node(YAML::NodeType::Map));  // reset, not =: = would write into the document
  } else if (node.IsScalar() && ref_dir) {
    // A name typed in a --set is looked up as if the top config file had named it.
    const bool typed = source.rfind("--set ", 0) == 0;
    ConfigReference ref;
    ref.folder = ref_dir;
    ref.name = node.Scalar();
    ref.referrer = typed ? stack_.front().file : file;
    ref.typed = typed;
    ref.data_dir = data_dir_;
    const Resolution found = resolve_config(ref);
    if (!found.ok()) {
      fail(node, source, path,
           "cannot find " + quote_value(ref.name) + " " + found.not_found_note(ref.folder));
    }
    std::string named_by = source;
    if (!typed && !node.Mark().is_null()) named_by += ":" + std::to_string(node.Mark().line + 1);
    file = found.path;
    node.reset(parse_file(file));
    origins_.record(path, file);
    // Appended once the file parses: an error stops the load, and a report lists what loaded.
    if (sources_) sources_->push_back({path, file, named_by, found.found});
  } else if (!node.IsMap()) {
    fail(node, source, path,
         std::string("expected a section") + (ref_dir ? " or a name" : "") + ", got " +
             quoted(node));
  }
  if (!origins_.has(path)) note_origin(node, source, path);
  stack_.push_back({node, path, file, {}});
  return true;
}

void YamlLoader::check_unknown_keys(const Frame& f) const {
  if (!f.node.IsMap()) return;
  for (auto it = f.node.begin(); it != f.node.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (std::find(f.seen.begin(), f.seen.end(), k) != f.seen.end()) continue;
    std::string known;
    for (const auto& s : f.seen) known += (known.empty() ? "" : ", ") + s;
    const std::string path = f.path.empty() ? k : f.path + "." + k;
    const std::string moved = moved_key_hint(path);
    // The likely typo first, then the whole section's keys.
    const std::string guess = moved.empty() ? did_you_mean(closest_keys(k, f.seen)) : "";
    fail(it->first, f.file, path,
         "unknown key (" + (guess.empty() ? "" : guess + " ") + "known here: " + known + ")" +
             moved);
  }
}

void YamlLoader::end_section() {
  check_unknown_keys(stack_.back());
  stack_.pop_back();
}

int YamlLoader::begin_list(const char* key, int) {
  std::string source;
  const YAML::Node node = lookup(key, &source);
  if (!node.IsDefined() || node.IsNull()) return -1;
  const std::string path = child_path(key);
  if (!node.IsSequence()) fail(node, source, path, "expected a list, got " + quoted(node));
  stack_.push_back({node, path, stack_.back().file, {}});
  return static_cast<int>(node.size());
}

void YamlLoader::begin_item(int index) {
  const Frame& list = stack_.back();
  const YAML::Node item = list.node[static_cast<std::size_t>(index)];
  const std::string path = list.path + "." + std::to_string(index);
  if (!item.IsMap()) fail(item, list.file, path, "expected a section, got " + quoted(item));
  stack_.push_back({item, path, list.file, {}});
}

void YamlLoader::end_item() {
  end_section();
}

void YamlLoader::end_list() {
  stack_.pop_back();
}

void YamlLoader::check(bool ok, const char* key, const std::string& what) {
  if (ok) return;
  const Frame& f = stack_.back();
  const std::string path = child_path(key);
  // A value given by --set is blamed on the --set, not on the file line it replaced.
  if (overrides_) {
    auto it = overrides_->find(path);
    if (it != overrides_->end()) {
      fail(YAML::Node(), set_source(it->first, it->second), path, what);
    }
  }
  // No Node assignment here: YAML::Node::operator= overwrites the node it refers to (here the
  // map being iterated), which corrupted the document and crashed.
  if (f.node.IsMap()) {
    for (auto it = f.node.begin(); it != f.node.end(); ++it) {
      if (it->first.Scalar() == key) fail(it->second, f.file, path, what);
    }
  }
  fail(f.node, f.file, path, what);
}

void YamlLoader::finish(const std::function<std::vector<std::string>()>& known_paths) {
  check_unknown_keys(stack_.front());
  if (!overrides_) return;
  for (const auto& [k, v] : *overrides_) {
    if (std::find(used_overrides_.begin(), used_overrides_.end(), k) == used_overrides_.end()) {
      const std::string moved = moved_key_hint(k);
      const std::string guess = moved.empty() ? did_you_mean(closest_keys(k, known_paths())) : "";
      throw InputError(set_source(k, v) + ": " + cut_value(k) + ": unknown key" + moved +
                       (guess.empty() ? "" : " (" + guess + ")"));
    }
  }
}

}  // namespace scalempa
