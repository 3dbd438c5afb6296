#include "models/config/key_reference.h"

#include <sstream>
#include <vector>

#include "models/util/number_text.h"

namespace scalempa {
namespace {

class ReferenceWriter : public ConfigVisitor {
 public:
  std::ostringstream out;

  using ConfigVisitor::integer;
  void number(const char* key, double& value, Range range, const char* doc) override {
    row(key, number_text(value), range.describe(), doc);
  }
  void integer(const char* key, std::int64_t& value, Range range, const char* doc) override {
    row(key, std::to_string(value), "whole, " + range.describe(), doc);
  }
  void flag(const char* key, bool& value, const char* doc) override {
    row(key, value ? "true" : "false", "true or false", doc);
  }
  void text(const char* key, std::string& value, const std::vector<std::string>& choices,
            const char* doc) override {
    std::string allowed = choices.empty() ? "text" : "";
    for (const auto& c : choices) allowed += (allowed.empty() ? "" : " \\| ") + c;
    row(key, value.empty() ? "(empty)" : value, allowed, doc);
  }
  void numbers(const char* key, std::vector<double>& value, int size, Range range,
               const char* doc) override {
    std::string v = "[";
    for (std::size_t i = 0; i < value.size(); ++i) v += (i ? ", " : "") + number_text(value[i]);
    row(key, v + "]",
        (size >= 0 ? std::to_string(size) + " numbers, each " : "numbers, each ") +
            range.describe(),
        doc);
  }
  void check(bool, const char*, const std::string&) override {}

 protected:
  bool begin_section(const char* key, const char*) override {
    path_.emplace_back(key);
    return true;
  }
  void end_section() override { path_.pop_back(); }
  int begin_list(const char* key, int current_size) override {
    path_.emplace_back(key);
    return current_size > 0 ? 1 : 0;  // the first item stands for all
  }
  void begin_item(int index) override { path_.push_back(std::to_string(index)); }
  void end_item() override { path_.pop_back(); }
  void end_list() override { path_.pop_back(); }

 private:
  void row(const char* key, const std::string& value, const std::string& range, const char* doc) {
    std::string p;
    for (const auto& s : path_) p += s + ".";
    out << "| `" << p << key << "` | " << value << " | " << range << " | " << doc << " |\n";
  }
  std::vector<std::string> path_;
};

}  // namespace

std::string key_reference(const RunConfig& config) {
  RunConfig copy = config;  // visit() takes non-const references
  ReferenceWriter w;
  w.out << "| key | value | accepted | meaning |\n| --- | --- | --- | --- |\n";
  copy.visit(w);
  return w.out.str();
}

}  // namespace scalempa
