#pragma once
// "Did you mean ...?" for an unknown key: the known key paths closest to the one typed, by edit
// distance over the whole dotted path and over its last part (so a key typed in the wrong
// section is found too).
#include <string>
#include <vector>

#include "models/config/visitor.h"

namespace scalempa {

// Up to `most` of `known` closest to `typed`, closest first (ties in name order); none if no
// key is close enough to be a likely typo.
std::vector<std::string> closest_keys(const std::string& typed,
                                      const std::vector<std::string>& known, std::size_t most = 3);

// "did you mean a, b or c?"; empty for no suggestions.
std::string did_you_mean(const std::vector<std::string>& suggestions);

// Every key and section path of a config struct (list items as `joints.0.name`).
class KeyPathCollector : public ConfigVisitor {
 public:
  std::vector<std::string> paths;

  using ConfigVisitor::integer;
  void number(const char* key, double&, Range, const char*) override { add(key); }
  void integer(const char* key, std::int64_t&, Range, const char*) override { add(key); }
  void flag(const char* key, bool&, const char*) override { add(key); }
  void text(const char* key, std::string&, const std::vector<std::string>&, const char*) override {
    add(key);
  }
  void numbers(const char* key, std::vector<double>&, int, Range, const char*) override {
    add(key);
  }
  void check(bool, const char*, const std::string&) override {}

 protected:
  bool begin_section(const char* key, const char*) override {
    add(key);
    path_.emplace_back(key);
    return true;
  }
  void end_section() override { path_.pop_back(); }
  int begin_list(const char* key, int current_size) override {
    add(key);
    path_.emplace_back(key);
    return current_size;
  }
  void begin_item(int index) override { path_.push_back(std::to_string(index)); }
  void end_item() override { path_.pop_back(); }
  void end_list() override { path_.pop_back(); }

 private:
  void add(const char* key) {
    std::string p;
    for (const auto& s : path_) p += s + ".";
    paths.push_back(p + key);
  }
  std::vector<std::string> path_;
};

template <class S>
std::vector<std::string> key_paths(const S& config) {
  S copy = config;  // visit() takes non-const references
  KeyPathCollector c;
  copy.visit(c);
  return c.paths;
}

}  // namespace scalempa
