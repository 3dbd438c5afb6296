#pragma once
// Writes a config struct, through its visit(), as JSON (for reports) or YAML (for check-config,
// whose output is itself a valid config).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/config/visitor.h"

namespace scalempa {

class JsonWriter : public ConfigVisitor {
 public:
  template <class S>
  static nlohmann::ordered_json write(S& config) {
    JsonWriter w;
    config.visit(w);
    return w.stack_.front();
  }

  using ConfigVisitor::integer;
  void number(const char* key, double& value, Range, const char*) override { top()[key] = value; }
  void integer(const char* key, std::int64_t& value, Range, const char*) override {
    top()[key] = value;
  }
  void flag(const char* key, bool& value, const char*) override { top()[key] = value; }
  void text(const char* key, std::string& value, const std::vector<std::string>&,
            const char*) override {
    top()[key] = value;
  }
  void numbers(const char* key, std::vector<double>& value, int, Range, const char*) override {
    top()[key] = value;
  }
  void check(bool, const char*, const std::string&) override {}
  bool every_variant_section() const override { return false; }

 protected:
  bool begin_section(const char* key, const char*) override;
  void end_section() override;
  int begin_list(const char* key, int current_size) override;
  void begin_item(int) override;
  void end_item() override;
  void end_list() override;

 private:
  JsonWriter() { stack_.emplace_back(nlohmann::ordered_json::object()); }
  nlohmann::ordered_json& top() { return stack_.back(); }

  std::vector<nlohmann::ordered_json> stack_;
  std::vector<std::string> keys_;
};

// Renders JSON as block-style YAML.
std::string to_yaml(const nlohmann::ordered_json& value);

}  // namespace scalempa
