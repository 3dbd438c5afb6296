#pragma once
// A module variant's own config keys: the section architecture.<family>.<variant>, declared by
// the variant (its registration line's traits, top/sim/variant_list.h, and its software twin,
// models/planning/kernel_twins.h), not by its family's shared struct. The loader, --set, the key
// reference and the resolved config see them like any other key, because a family's config
// struct visits the sections it was given (VariantSections).
//
//   VariantKeys().integer("fanout", 8, between(4, 64), "entries per MBR-tree node")
//
// A value type: the declared keys with their current values. Readers ask by name
// (integer_value("fanout")); asking for a key that was never declared is a bug (logic_error).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "models/config/visitor.h"

namespace scalempa {

class VariantKeys {
 public:
  // Declarations, builder style; each returns *this. A key declared twice is a logic_error.
  VariantKeys& integer(std::string key, std::int64_t value, Range range, std::string doc);
  VariantKeys& number(std::string key, double value, Range range, std::string doc);
  VariantKeys& flag(std::string key, bool value, std::string doc);
  // Every key of `more` added after these (a twin's keys and the module's own, in one section).
  VariantKeys& add(const VariantKeys& more);

  std::int64_t integer_value(const std::string& key) const;
  double number_value(const std::string& key) const;
  bool flag_value(const std::string& key) const;

  bool empty() const { return keys_.empty(); }
  std::vector<std::string> names() const;
  // Visits every key with its declared range and doc (loading checks them, writers print them).
  void visit(ConfigVisitor& v);

 private:
  enum class Kind { kInteger, kNumber, kFlag };
  struct Key {
    std::string name;
    Kind kind = Kind::kInteger;
    std::int64_t integer = 0;
    double number = 0;
    bool flag = false;
    Range range;
    std::string doc;
  };
  const Key& find(const std::string& key, Kind kind) const;
  VariantKeys& declare(Key key);

  std::vector<Key> keys_;
};

// The own sections of one family's variants, by variant name: what the family's config struct
// visits after its shared keys. Empty unless the config was loaded with a variant registry
// (load_run_config's `declare`), which gives every variant that declares keys its section.
class VariantSections {
 public:
  // A logic_error if the variant already has one (a registry declares each once).
  void declare(const std::string& variant, VariantKeys keys);
  bool has(const std::string& variant) const;
  // The variant's section as loaded; a logic_error if it was never declared.
  const VariantKeys& of(const std::string& variant) const;

  // Loading and the key reference visit every section, so any variant's key may be given (as
  // every shared key may, whichever variant is selected); the resolved config holds only the
  // `selected` variant's (ConfigVisitor::every_variant_section).
  void visit(ConfigVisitor& v, const std::string& selected);

 private:
  std::vector<std::pair<std::string, VariantKeys>> sections_;
};

}  // namespace scalempa
