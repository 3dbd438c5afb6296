#pragma once
// Fills a config struct from a YAML file through its visit(), checking every key.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "models/config/key_origins.h"
#include "models/config/key_suggestions.h"
#include "models/config/resolve_config.h"
#include "models/config/visitor.h"

namespace scalempa {

// Command-line overrides: "a.b.c" -> "value" (the value is parsed as YAML).
using Overrides = std::map<std::string, std::string>;

// Parses "a.b.c=value" into `overrides`; throws InputError on a malformed argument.
void add_override(Overrides& overrides, const std::string& assignment);

class YamlLoader : public ConfigVisitor {
 public:
  // `data_dir`: the last place a named reference (robot: drone) is looked for (resolve_config).
  YamlLoader(std::string file, YAML::Node root, std::string data_dir, const Overrides* overrides);

  // Loads `file` into `target`. Any unknown key, wrong type or out-of-range value throws
  // InputError("file:line: key.path: what is wrong"). Overrides not used by any key are an error.
  // `origins`, if given, receives where every key that was set came from; `sources`, if given,
  // gets each file a name or path in it loaded appended, in load order.
  template <class S>
  static void load(const std::string& file, S& target, const std::string& data_dir,
                   const Overrides* overrides = nullptr, KeyOrigins* origins = nullptr,
                   ConfigSources* sources = nullptr) {
    const S before = target;
    try {
      load_once(file, target, data_dir, overrides, origins, sources);
    } catch (const KeyCheckError& e) {
      // A check that fails on a file's key may fail only because a --set changed another key
      // (--set robot.kind=serial, and the drone file's joints). Then the --set is to blame: the
      // first one without which the config loads.
      if (!overrides || e.from_set()) throw;
      for (const auto& [key, value] : *overrides) {
        Overrides others = *overrides;
        others.erase(key);
        S trial = before;
        try {
          load_once(file, trial, data_dir, &others, nullptr, nullptr);
        } catch (const InputError&) {
          continue;
        }
        throw e.blamed_on(key, value);
      }
      throw;
    }
  }

  // A failed key check: where the key was given, its path, what is wrong.
  class KeyCheckError : public InputError {
   public:
    KeyCheckError(std::string where, std::string path, std::string what)
        : InputError(where + ": " + path + ": " + what),
          where_(std::move(where)),
          path_(std::move(path)),
          what_(std::move(what)) {}
    bool from_set() const { return where_.rfind("--set ", 0) == 0; }
    // The same failure, blamed on `--set key=value`.
    InputError blamed_on(const std::string& key, const std::string& value) const;

   private:
    std::string where_, path_, what_;
  };

  template <class S>
  static void load_once(const std::string& file, S& target, const std::string& data_dir,
                        const Overrides* overrides, KeyOrigins* origins, ConfigSources* sources) {
    YamlLoader loader(file, parse_file(file), data_dir, overrides);
    loader.sources_ = sources;
    target.visit(loader);
    loader.finish([&target] { return key_paths(target); });
    if (origins) *origins = loader.origins_;
  }

  // Parses a YAML file whose top level is a mapping; a duplicate key anywhere is an error naming
  // both lines.
  static YAML::Node parse_file(const std::string& file);

  using ConfigVisitor::integer;
  void number(const char* key, double& value, Range range, const char* doc) override;
  void integer(const char* key, std::int64_t& value, Range range, const char* doc) override;
  void flag(const char* key, bool& value, const char* doc) override;
  void text(const char* key, std::string& value, const std::vector<std::string>& choices,
            const char* doc) override;
  void numbers(const char* key, std::vector<double>& value, int size, Range range,
               const char* doc) override;

  void check(bool ok, const char* key, const std::string& what) override;

  // Checks the root's keys and the overrides once the whole struct has been visited;
  // `known_paths` gives every key of the struct, for the suggestions of an unknown --set.
  void finish(const std::function<std::vector<std::string>()>& known_paths);

 protected:
  bool begin_section(const char* key, const char* ref_dir) override;
  void end_section() override;
  int begin_list(const char* key, int current_size) override;
  void begin_item(int index) override;
  void end_item() override;
  void end_list() override;

 private:
  struct Frame {
    YAML::Node node;   // a map, or a sequence for lists
    std::string path;  // "planner.neighbor"
    std::string file;
    std::vector<std::string> seen;  // keys visited in this map
  };

  std::string child_path(const std::string& key) const;
  // The node for `key` in the current map (or the override for it); null if absent.
  YAML::Node lookup(const char* key, std::string* source);
  [[noreturn]] void fail(const YAML::Node& node, const std::string& source, const std::string& path,
                         const std::string& what) const;
  void check_unknown_keys(const Frame& frame) const;
  // Records where the value of `path` came from, for KeyOrigins.
  void note_origin(const YAML::Node& node, const std::string& source, const std::string& path);

  std::string data_dir_;
  const Overrides* overrides_;
  ConfigSources* sources_ = nullptr;
  std::vector<std::string> used_overrides_;
  std::vector<Frame> stack_;
  KeyOrigins origins_;
};

}  // namespace scalempa
