#pragma once
// YAML read within bounds. yaml-cpp builds a node graph in which an alias shares its anchor's
// node: an alias inside its own anchor is a cycle (walking it never ends), and nine levels of
// nine aliases are a 400-byte DAG that is 387 million nodes when walked. So the event stream is
// checked first, before any node is built: nesting depth, the size the document has once every
// alias is expanded, and no alias to an anchor that is still open.
#include <cstddef>
#include <string>

#include <yaml-cpp/yaml.h>

namespace scalempa {

// Lists and maps nested deeper than this are an error (the shipped configs use at most 5).
constexpr int kMaxYamlDepth = 64;
// Nodes in a document with its aliases expanded (the largest shipped config, tech/28nm.yaml,
// has 599).
constexpr std::size_t kMaxYamlNodes = 100000;

// The first document of `text`, checked as above and for UTF-8. `source` names it in errors:
// a file (errors add ":LINE") or a "--set KEY=VALUE" (`with_lines` false). Throws InputError.
YAML::Node load_yaml_bounded(const std::string& text, const std::string& source, bool with_lines);

}  // namespace scalempa
