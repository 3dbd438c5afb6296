#include "top/report/netlist_dot_units.h"

#include <cctype>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "top/report/dot_text.h"

namespace scalempa {
namespace {

// One module's cluster as it is written: the FIFOs and units it built, by their names inside the
// module ("ns_lane0_collect", "ns_lane0.lookup"), and which of them are drawn yet. Node IDs are
// "MODULE.NAME", the FIFOs' SystemC names below the top, so they cannot meet a module's ID.
class Drawing {
 public:
  Drawing(std::ostream& o, const DesignDescription& d, const PartInfo& p) : o_(o), part_(p.name) {
    const std::string prefix = part_ + ".";
    for (const FifoStats& f : d.fifos) {
      const auto top = f.name.find('.');
      const std::string name = top == std::string::npos ? f.name : f.name.substr(top + 1);
      if (name.rfind(prefix, 0) == 0) fifos_.push_back({name.substr(prefix.size()), f.depth});
    }
    for (const BuiltUnit& u : d.units)
      if (u.part == part_) units_.push_back({u.name, u.kind});
  }

  std::string id(const std::string& name) const { return part_ + "." + name; }
  bool has_fifo(const std::string& name) const { return find(fifos_, name) != nullptr; }
  bool has_unit(const std::string& name) const { return find(units_, name) != nullptr; }

  // The FIFO's node, if the module built it: its ID, or "" if not.
  std::string fifo(const std::string& name) {
    const Item* f = find(fifos_, name);
    if (f == nullptr || !drawn_.insert("fifo " + name).second) return f ? id(name) : "";
    line(dot_quoted(id(name)) +
         " [shape=cds, label=" + dot_quoted(name + "\ndepth " + std::to_string(f->depth)) + "]");
    return id(name);
  }

  // A stage's node `name`, labelled `label` and, when the module built the unit `unit` it keeps
  // busy, that unit's kind.
  std::string stage(const std::string& name, const std::string& label, const std::string& unit) {
    const Item* u = find(units_, unit);
    if (u != nullptr) drawn_.insert("unit " + unit);
    line(dot_quoted(id(name)) + " [shape=box, style=rounded, label=" +
         dot_quoted(label + (u ? "\nunit " + u->value : "")) + "]");
    return id(name);
  }

  // Held until the module's cluster ends: an edge written inside a lane's cluster would pull a
  // node of another cluster (the shared queue) into it.
  void edge(const std::string& from, const std::string& to, const std::string& attributes = "") {
    if (from.empty() || to.empty()) return;
    edges_.push_back(dot_quoted(from) + " -> " + dot_quoted(to) +
                     (attributes.empty() ? "" : " [" + attributes + "]"));
  }
  void write_edges() {
    for (const std::string& e : edges_) line(e);
    edges_.clear();
  }
  const std::string& module() const { return part_; }

  void open(const std::string& cluster, const std::string& label) {
    o_ << indent_ << "subgraph " << dot_quoted("cluster_" + id(cluster)) << " {\n";
    indent_ += "  ";
    line("label=" + dot_quoted(label));
  }
  void close() {
    indent_.resize(indent_.size() - 2);
    o_ << indent_ << "}\n";
  }

  // The indices i of the lanes or units "PREFIXi" ("ns_lane0") the module built a FIFO or unit
  // of, in order: the design's count, not the config's.
  std::vector<int> groups(const std::string& prefix) const {
    std::set<int> found;
    for (const auto* items : {&fifos_, &units_}) {
      for (const Item& i : *items) {
        if (i.name.rfind(prefix, 0) != 0) continue;
        std::size_t end = prefix.size();
        while (end < i.name.size() && std::isdigit(static_cast<unsigned char>(i.name[end]))) ++end;
        if (end == prefix.size() || end - prefix.size() > 9 || end == i.name.size()) continue;
        if (i.name[end] == '_' || i.name[end] == '.')
          found.insert(std::stoi(i.name.substr(prefix.size(), end - prefix.size())));
      }
    }
    return {found.begin(), found.end()};
  }

  std::vector<std::string> units_of_kind(const std::string& kind) const {
    std::vector<std::string> out;
    for (const Item& u : units_)
      if (u.value == kind) out.push_back(u.name);
    return out;
  }

  // Every FIFO and unit of the group `group` ("ns_lane0"; empty: the whole module) not drawn yet,
  // unconnected: a stage no pipeline below knows stays visible.
  void rest(const std::string& group) {
    const auto in_group = [&](const std::string& name) {
      return group.empty() || (name.rfind(group, 0) == 0 && name.size() > group.size() &&
                               (name[group.size()] == '_' || name[group.size()] == '.'));
    };
    for (const Item& f : fifos_)
      if (in_group(f.name)) fifo(f.name);
    for (const Item& u : units_) {
      if (!in_group(u.name) || drawn_.count("unit " + u.name)) continue;
      stage(u.name, u.name, u.name);
    }
  }

 private:
  struct Item {
    std::string name;
    std::string value;  // a unit's kind
    int depth = 0;      // a FIFO's
    Item(std::string n, int d) : name(std::move(n)), depth(d) {}
    Item(std::string n, std::string v) : name(std::move(n)), value(std::move(v)) {}
  };
  static const Item* find(const std::vector<Item>& items, const std::string& name) {
    for (const Item& i : items)
      if (i.name == name) return &i;
    return nullptr;
  }
  void line(const std::string& text) { o_ << indent_ << text << ";\n"; }

  std::ostream& o_;
  std::string part_;
  std::string indent_ = "    ";
  std::vector<Item> fifos_, units_;
  std::set<std::string> drawn_;
  std::vector<std::string> edges_;
};

// A pipeline stage: the stage buffer it reads (empty: none), its node, label and unit.
struct Step {
  std::string fifo, name, label, unit;
};

// The steps in order, each behind its stage buffer when built, from `from`; returns the last
// stage's node.
std::string chain(Drawing& g, const std::vector<Step>& steps, std::string from = "") {
  for (const Step& s : steps) {
    const std::string buffer = s.fifo.empty() ? "" : g.fifo(s.fifo);
    const std::string node = g.stage(s.name, s.label, s.unit);
    g.edge(from, buffer.empty() ? node : buffer);
    g.edge(buffer, node);
    from = node;
  }
  return from;
}

// Neighbor Search (modules/neighbor_search/neighbor_search_module.h): lanes of lookup > collect >
// distance > finish, the distance tasks queued to the shared pool of distance units, the steered
// samples through deduplication.
void neighbor_search(Drawing& g) {
  std::vector<std::string> distance, finish;
  for (int l : g.groups("ns_lane")) {
    const std::string p = "ns_lane" + std::to_string(l);
    g.open(p, p);
    g.edge(g.module(), g.id(p + ".lookup"));  // search_jobs: whichever lane is free
    chain(g, {{"", p + ".lookup", "lookup", p + ".lookup"},
              {p + "_collect", p + ".collect", "collect", ""},
              {p + "_distance", p + ".distance", "distance", ""}});
    distance.push_back(g.id(p + ".distance"));
    finish.push_back(chain(g, {{p + "_finish", p + ".finish", "finish (steer)", p + ".steer"}},
                           distance.back()));
    g.rest(p);
    g.close();
  }
  const std::string chunks = g.fifo("ns_chunks");
  const std::vector<std::string> pool = g.units_of_kind("ns_distance");
  if (!pool.empty()) {
    g.open("distance_units", "distance units (shared by the lanes)");
    for (const std::string& u : pool) g.edge(chunks, g.stage(u, u, u));
    g.close();
  }
  for (const std::string& d : distance) {
    g.edge(d, chunks);
    if (!pool.empty()) {
      g.edge(g.id(pool.front()), d,
             "ltail=" + dot_quoted("cluster_" + g.id("distance_units")) +
                 ", style=dashed, label=\"results\"");
    }
  }
  const std::string dedup = g.fifo("ns_dedup");
  const std::string stage = g.has_unit("ns.dedup") ? g.stage("ns.dedup", "dedup", "ns.dedup") : "";
  for (const std::string& f : finish) g.edge(f, dedup.empty() ? stage : dedup);
  g.edge(dedup, stage);
}

// Collision Check (modules/collision_check/collision_check_module.h): the shared check-point
// queue, then per unit kinematics > gather > load > sat, where the grid variant's gather is its
// own cell generation > address collection > collector.
void collision_check(Drawing& g) {
  const std::string points = g.fifo("cc_check_points");
  g.edge(g.module(), points);  // every motion's check points
  for (int u : g.groups("cc_unit")) {
    const std::string p = "cc_unit" + std::to_string(u);
    g.open(p, p);
    std::vector<Step> steps{{"", p + ".kinematics", "kinematics", p + ".kinematics"}};
    if (g.has_fifo(p + "_cells")) {
      steps.push_back({p + "_gather", p + ".cells", "cell generation", p + ".cells"});
      steps.push_back({p + "_cells", p + ".collect", "address collection", ""});
      steps.push_back({p + "_collect", p + ".collector", "collector", p + ".collector"});
      // The box testers (with planner.obstacle_grid.aabb_test) work after the OBB load.
      steps.push_back({p + "_load", p + ".load", "load", p + ".box_test"});
    } else {
      // The MBR tree's box testers work in its gather.
      steps.push_back({p + "_gather", p + ".gather", "gather", p + ".box_test"});
      steps.push_back({p + "_load", p + ".load", "load", ""});
    }
    steps.push_back({p + "_sat", p + ".sat", "sat", p + ".sat"});
    chain(g, steps);
    g.edge(points, g.id(p + ".kinematics"));
    g.rest(p);
    g.close();
  }
}

// Tree Refinement (modules/tree_refinement/tree_refinement_module.h): a batch's validation (with
// re-execution), its parents and rewires, then the tree update that commits it.
void tree_refinement(Drawing& g) {
  std::vector<Step> steps;
  if (g.has_unit("tr.validate")) steps.push_back({"", "tr.validate", "validate", "tr.validate"});
  if (g.has_unit("tr.refine"))
    steps.push_back({"", "tr.refine", "refine (parent + rewire)", "tr.refine"});
  if (g.has_unit("tr.update")) steps.push_back({"", "tr.update", "update (commit)", "tr.update"});
  chain(g, steps, g.module());
}

// Sampling (modules/sampling/sampling_module.h): one unit draws a batch's samples.
void sampling(Drawing& g) {
  if (g.has_unit("sampling")) chain(g, {{"", "sampling", "sample", "sampling"}}, g.module());
}

}  // namespace

void module_cluster(std::ostream& o, const DesignDescription& d, const PartInfo& p) {
  o << "  subgraph " << dot_quoted("cluster_" + p.name) << " {\n"
    << "    label=" << dot_quoted(p.name) << ";\n"
    << "    " << dot_quoted(p.name)
    << " [shape=box, style=bold, label=" << dot_quoted(p.name + "\n" + p.variant) << "];\n";
  Drawing g(o, d, p);
  if (p.family == "sampling") sampling(g);
  if (p.family == "neighbor_search") neighbor_search(g);
  if (p.family == "collision_check") collision_check(g);
  if (p.family == "tree_refinement") tree_refinement(g);
  g.rest("");
  g.write_edges();
  o << "  }\n";
}

}  // namespace scalempa
