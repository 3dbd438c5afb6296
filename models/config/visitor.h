#pragma once
// Config structs describe their keys once, in a `visit` member:
//
//   template <class V> void visit(V& v) {
//     v.number("stride", stride, {0.0, 1e9, false}, "steering step in C-space units");
//     v.section("neighbor", neighbor);
//   }
//
// Defaults are the members' initialisers. The same description drives loading from YAML (with
// unknown-key, type and range checks that name the file, line and key path), `--set` overrides,
// and writing the resolved config into reports, so the three can never disagree.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace scalempa {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;

  bool contains(double x) const { return (min_inclusive ? x >= min : x > min) && x <= max; }
  std::string describe() const;
};

inline Range at_least(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), true};
}
inline Range above(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false};
}
inline Range between(double lo, double hi) {
  return {lo, hi, true};
}

// What every config visitor implements. Config structs call the typed entry points; `section`
// and `list` recurse through the struct's own visit().
class ConfigVisitor {
 public:
  virtual ~ConfigVisitor() = default;

  virtual void number(const char* key, double& value, Range range, const char* doc) = 0;
  virtual void integer(const char* key, std::int64_t& value, Range range, const char* doc) = 0;
  virtual void flag(const char* key, bool& value, const char* doc) = 0;
  // `choices` empty: any string.
  virtual void text(const char* key, std::string& value, const std::vector<std::string>& choices,
                    const char* doc) = 0;
  // A list of numbers; `size` < 0: any length.
  virtual void numbers(const char* key, std::vector<double>& value, int size, Range range,
                       const char* doc) = 0;

  // `ref_dir` non-null: the section may instead be a name (<ref_dir>/<name>.yaml) or a path, the
  // file found by resolve_config (models/config/resolve_config.h).
  template <class S>
  void section(const char* key, S& s, const char* ref_dir = nullptr) {
    if (begin_section(key, ref_dir)) {
      s.visit(*this);
      end_section();
    }
  }

  // Whether a family visits the own sections of variants other than the selected one
  // (models/config/variant_keys.h): loading and the key reference do, so any variant's key may be
  // given; a writer of the resolved config does not, so it holds the selected variant's alone.
  virtual bool every_variant_section() const { return true; }

  // A cross-field rule: if `ok` is false, loading fails naming the current file and
  // `key` within the current section. Writers ignore it.
  virtual void check(bool ok, const char* key, const std::string& what) = 0;

  template <class S>
  void list(const char* key, std::vector<S>& items) {
    const int n = begin_list(key, static_cast<int>(items.size()));
    if (n < 0) return;
    items.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      begin_item(i);
      items[static_cast<std::size_t>(i)].visit(*this);
      end_item();
    }
    end_list();
  }

  // Convenience for int members.
  void integer(const char* key, int& value, Range range, const char* doc) {
    std::int64_t v = value;
    integer(key, v, range, doc);
    value = static_cast<int>(v);
  }

 protected:
  // Returns false if the section is absent and should be left at its defaults.
  virtual bool begin_section(const char* key, const char* ref_dir) = 0;
  virtual void end_section() = 0;
  // Returns the number of items, or -1 if the list is absent (left as it is).
  virtual int begin_list(const char* key, int current_size) = 0;
  virtual void begin_item(int index) = 0;
  virtual void end_item() = 0;
  virtual void end_list() = 0;
};

}  // namespace scalempa
