#include "models/config/variant_keys.h"

#include <stdexcept>

namespace scalempa {

VariantKeys& VariantKeys::declare(Key key) {
  for (const Key& k : keys_) {
    if (k.name == key.name) throw std::logic_error("variant key '" + key.name + "' declared twice");
  }
  keys_.push_back(std::move(key));
  return *this;
}

VariantKeys& VariantKeys::integer(std::string key, std::int64_t value, Range range,
                                  std::string doc) {
  Key k;
  k.name = std::move(key);
  k.kind = Kind::kInteger;
  k.integer = value;
  k.range = range;
  k.doc = std::move(doc);
  return declare(std::move(k));
}

VariantKeys& VariantKeys::number(std::string key, double value, Range range, std::string doc) {
  Key k;
  k.name = std::move(key);
  k.kind = Kind::kNumber;
  k.number = value;
  k.range = range;
  k.doc = std::move(doc);
  return declare(std::move(k));
}

VariantKeys& VariantKeys::flag(std::string key, bool value, std::string doc) {
  Key k;
  k.name = std::move(key);
  k.kind = Kind::kFlag;
  k.flag = value;
  k.doc = std::move(doc);
  return declare(std::move(k));
}

VariantKeys& VariantKeys::add(const VariantKeys& more) {
  for (const Key& k : more.keys_) declare(k);
  return *this;
}

const VariantKeys::Key& VariantKeys::find(const std::string& key, Kind kind) const {
  for (const Key& k : keys_) {
    if (k.name == key && k.kind == kind) return k;
  }
  throw std::logic_error("variant key '" + key + "' is not declared with that type");
}

std::int64_t VariantKeys::integer_value(const std::string& key) const {
  return find(key, Kind::kInteger).integer;
}

double VariantKeys::number_value(const std::string& key) const {
  return find(key, Kind::kNumber).number;
}

bool VariantKeys::flag_value(const std::string& key) const {
  return find(key, Kind::kFlag).flag;
}

std::vector<std::string> VariantKeys::names() const {
  std::vector<std::string> out;
  for (const Key& k : keys_) out.push_back(k.name);
  return out;
}

void VariantKeys::visit(ConfigVisitor& v) {
  for (Key& k : keys_) {
    switch (k.kind) {
      case Kind::kInteger:
        v.integer(k.name.c_str(), k.integer, k.range, k.doc.c_str());
        break;
      case Kind::kNumber:
        v.number(k.name.c_str(), k.number, k.range, k.doc.c_str());
        break;
      case Kind::kFlag:
        v.flag(k.name.c_str(), k.flag, k.doc.c_str());
        break;
    }
  }
}

void VariantSections::declare(const std::string& variant, VariantKeys keys) {
  if (has(variant)) throw std::logic_error("variant '" + variant + "' has keys declared twice");
  sections_.emplace_back(variant, std::move(keys));
}

bool VariantSections::has(const std::string& variant) const {
  for (const auto& s : sections_) {
    if (s.first == variant) return true;
  }
  return false;
}

const VariantKeys& VariantSections::of(const std::string& variant) const {
  for (const auto& s : sections_) {
    if (s.first == variant) return s.second;
  }
  throw std::logic_error("variant '" + variant +
                         "' has no key section (the config was loaded without its registry)");
}

void VariantSections::visit(ConfigVisitor& v, const std::string& selected) {
  for (auto& [name, keys] : sections_) {
    if (v.every_variant_section() || name == selected) v.section(name.c_str(), keys);
  }
}

}  // namespace scalempa
