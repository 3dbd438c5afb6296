#pragma once
// The nodes, clusters and edges of a DOT file as `scalempa netlist --dot` writes it (one statement
// a line, quoted IDs), so tests can count what each cluster holds.
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace scalempa {

struct DotGraph {
  struct Node {
    std::string cluster;  // the innermost cluster it is declared in; empty: the top level
    std::string attributes, label;
  };
  std::map<std::string, Node> nodes;
  std::vector<std::string> clusters;          // in order
  std::map<std::string, std::string> parent;  // a cluster's enclosing cluster
  std::vector<std::pair<std::string, std::string>> edges;
  bool balanced = false;  // every subgraph closed, then the graph, once

  // The nodes declared directly in `cluster`.
  std::vector<std::string> nodes_in(const std::string& cluster) const {
    std::vector<std::string> out;
    for (const auto& [id, n] : nodes)
      if (n.cluster == cluster) out.push_back(id);
    return out;
  }
  // The clusters whose name matches `pattern` (std::regex, whole name).
  std::vector<std::string> clusters_matching(const std::string& pattern) const {
    const std::regex re(pattern);
    std::vector<std::string> out;
    for (const std::string& c : clusters)
      if (std::regex_match(c, re)) out.push_back(c);
    return out;
  }
};

inline DotGraph parse_dot(const std::string& text) {
  static const std::regex subgraph(R"re(\s*subgraph "([^"]+)" \{)re");
  static const std::regex edge(R"re(\s*"([^"]+)" -> "([^"]+)"( \[.*\])?;)re");
  static const std::regex node(R"re(\s*"([^"]+)" \[(.*)\];)re");
  static const std::regex label(R"re(label="((?:[^"\\]|\\.)*)")re");
  DotGraph g;
  std::vector<std::string> open;
  int unmatched = 0;  // closing braces with no subgraph open: the graph's own, once
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_match(line, m, subgraph)) {
      g.clusters.push_back(m[1]);
      g.parent[m[1]] = open.empty() ? "" : open.back();
      open.push_back(m[1]);
    } else if (line.find_first_not_of(' ') != std::string::npos &&
               line.substr(line.find_first_not_of(' ')) == "}") {
      if (open.empty()) {
        ++unmatched;
      } else {
        open.pop_back();
      }
    } else if (std::regex_match(line, m, edge)) {
      g.edges.emplace_back(m[1], m[2]);
    } else if (std::regex_match(line, m, node)) {
      DotGraph::Node n{open.empty() ? "" : open.back(), m[2], ""};
      std::smatch l;
      const std::string attributes = m[2];
      if (std::regex_search(attributes, l, label)) n.label = l[1];
      g.nodes[m[1]] = n;
    }
  }
  g.balanced = unmatched == 1 && open.empty();
  return g;
}

}  // namespace scalempa
