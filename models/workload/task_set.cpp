#include "models/workload/task_set.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "models/planning/ompl_certifier.h"
#include "models/robot/robot.h"
#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "models/util/json_bounds.h"
#include "models/util/json_text.h"
#include "models/util/number_text.h"

namespace scalempa {
namespace {

using Json = nlohmann::ordered_json;

Json vec_json(const Eigen::Ref<const Eigen::VectorXd>& v) {
  Json a = Json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

// Reads fields with errors that say where.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(file_ + ": " + key + ": " + what);
  }

  const Json& field(const Json& obj, const std::string& path, const char* key) const {
    if (!obj.is_object()) fail(path, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(join(path, key), "missing");
    return *it;
  }

  double number(const Json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, "not a finite number");
    return x;
  }

  // A whole number in [0, max] (max at most 2^53 - 1, so every such value is exact as a double).
  double whole(const Json& v, const std::string& path, double max) const {
    const std::string range =
        "expected a whole number from 0 to " + std::to_string(static_cast<long long>(max));
    if (v.is_number_unsigned()) {
      if (static_cast<double>(v.get<std::uint64_t>()) > max) fail(path, range);
      return static_cast<double>(v.get<std::uint64_t>());
    }
    if (v.is_number_integer()) {  // signed: only negative values get here
      if (v.get<std::int64_t>() < 0 || static_cast<double>(v.get<std::int64_t>()) > max)
        fail(path, range);
      return static_cast<double>(v.get<std::int64_t>());
    }
    const double x = number(v, path);
    if (x != std::floor(x) || x < 0 || x > max) fail(path, range);
    return x;
  }

  std::vector<double> numbers(const Json& v, const std::string& path, int size) const {
    if (!v.is_array()) fail(path, "expected a list of numbers");
    if (size >= 0 && static_cast<int>(v.size()) != size) {
      fail(path, "expected " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i)
      out.push_back(number(v[i], path + "." + std::to_string(i)));
    return out;
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

 private:
  std::string file_;
};

// The line (from 1) of the byte at 1-based `byte` of `text`.
int line_at(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(byte, text.size());
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
}

Obb read_obb(const Reader& r, const Json& o, const std::string& path) {
  Obb b;
  const auto c = r.numbers(r.field(o, path, "center"), path + ".center", 3);
  const auto h = r.numbers(r.field(o, path, "half_extents"), path + ".half_extents", 3);
  b.center = Vec3(c[0], c[1], c[2]);
  b.half_extents = Vec3(h[0], h[1], h[2]);
  // Bounds in the units of the config's lengths (robot_spec.h), so that grids over the obstacles
  // stay bounded.
  if ((b.center.array().abs() > 1e6).any()) r.fail(path + ".center", "must be within +-1e6");
  if ((b.half_extents.array() <= 0).any() || (b.half_extents.array() > 1e5).any())
    r.fail(path + ".half_extents", "must all be > 0 and at most 1e5");
  const Json& rot = r.field(o, path, "rotation");
  const std::string rp = path + ".rotation";
  std::vector<double> m;
  if (rot.is_array() && rot.size() == 3 && rot[0].is_array()) {
    for (std::size_t i = 0; i < 3; ++i) {
      const auto row = r.numbers(rot[i], rp + "." + std::to_string(i), 3);
      m.insert(m.end(), row.begin(), row.end());
    }
  } else {
    m = r.numbers(rot, rp, 9);  // also accept a flat row-major list of 9
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b.rotation(i, j) = m[static_cast<std::size_t>(3 * i + j)];
  const double err = (b.rotation.transpose() * b.rotation - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (err > 1e-6 || b.rotation.determinant() < 0) {
    r.fail(rp, "is not a rotation (orthonormal, determinant +1)");
  }
  return b;
}

Config read_config(const Reader& r, const Json& v, const std::string& path) {
  const auto q = r.numbers(v, path, -1);
  if (q.empty() || static_cast<int>(q.size()) > kMaxDof) {
    r.fail(path, "expected 1 to " + std::to_string(kMaxDof) + " joint values");
  }
  Config c(static_cast<int>(q.size()));
  for (std::size_t i = 0; i < q.size(); ++i) c[static_cast<int>(i)] = q[i];
  return c;
}

// The most states a certificate's path may have.
constexpr std::size_t kMaxCertificateStates = 10000;
// The most check points all of a certificate's motions may need (bounded work on load).
constexpr double kMaxCertificateCheckPoints = 1 << 18;

Certificate read_certificate(const Reader& r, const Json& c, const std::string& path) {
  if (!c.is_object()) r.fail(path, "expected an object");
  for (auto it = c.begin(); it != c.end(); ++it) {
    const std::string& key = it.key();
    if (key != "planner" && key != "resolution" && key != "path" && key != "length")
      r.fail(path + "." + one_line(key),
             "unknown key (expected planner, resolution, path, length)");
  }
  Certificate out;
  const Json& planner = r.field(c, path, "planner");
  if (!planner.is_string() || (planner != "RRTConnect" && planner != "RRTstar"))
    r.fail(path + ".planner", "expected \"RRTstar\" or \"RRTConnect\"");
  out.planner = planner.get<std::string>();
  out.resolution = r.number(r.field(c, path, "resolution"), path + ".resolution");
  if (!(out.resolution > 0 && out.resolution <= 1e6))
    r.fail(path + ".resolution", "must be > 0 and at most 1e6 (as planner.collision_resolution)");
  const Json& states = r.field(c, path, "path");
  if (!states.is_array() || states.size() < 2)
    r.fail(path + ".path", "expected a list of at least 2 states");
  if (states.size() > kMaxCertificateStates)
    r.fail(path + ".path", "more than " + std::to_string(kMaxCertificateStates) + " states");
  for (std::size_t k = 0; k < states.size(); ++k)
    out.path.push_back(read_config(r, states[k], path + ".path." + std::to_string(k)));
  out.length = r.number(r.field(c, path, "length"), path + ".length");
  if (out.length < 0) r.fail(path + ".length", "must be >= 0");
  return out;
}

// Why task `t`'s certificate does not hold for `robot`, or "" if it does. `key` is where it is.
std::string certificate_problem(const Task& t, const Robot& robot, std::string* key) {
  const Certificate& c = *t.certificate;
  for (std::size_t k = 0; k < c.path.size(); ++k) {
    *key = "path." + std::to_string(k);
    const Config& q = c.path[k];
    if (q.size() != robot.dof()) {
      return "has " + std::to_string(q.size()) + " values, robot " + robot.name() + " has " +
             std::to_string(robot.dof()) + " degrees of freedom";
    }
    if (!robot.within_limits(q)) return "is outside the joint limits";
  }
  if (c.path.front() != t.start) {
    *key = "path.0";
    return "is not the task's start";
  }
  if (c.path.back() != t.goal) {
    *key = "path." + std::to_string(c.path.size() - 1);
    return "is not the task's goal";
  }
  double length = 0, points = 0;
  for (std::size_t k = 1; k < c.path.size(); ++k) {
    const double d = (c.path[k] - c.path[k - 1]).norm();
    length += d;
    points += std::ceil(d / c.resolution) + 1;
  }
  if (points > kMaxCertificateCheckPoints) {
    *key = "resolution";
    return "the path needs more than 2^18 check points at this resolution";
  }
  if (!(std::abs(c.length - length) <= 1e-9 * std::max(1.0, length))) {
    *key = "length";
    return "is " + number_text(c.length) + ", the path's length is " + number_text(length);
  }
  const int bad = first_colliding_segment(robot, t.obstacles, c.path, c.resolution);
  if (bad >= 0) {
    *key = "path";  // (state 0 is the start, already found free)
    return "the motion from state " + std::to_string(bad) + " to state " + std::to_string(bad + 1) +
           " is in collision (at resolution " + number_text(c.resolution) + ", swept margin)";
  }
  return "";
}

}  // namespace

nlohmann::ordered_json to_json(const TaskSet& set) {
  Json root;
  root["format"] = "scalempa-tasks";
  root["version"] = 1;
  root["robot"] = set.robot;
  root["setting"] = {{"workspace", set.setting.workspace},
                     {"obstacles", set.setting.obstacles},
                     {"tasks", set.setting.tasks},
                     {"seed", set.setting.seed},
                     {"axis_aligned", set.setting.axis_aligned}};
  if (set.setting.certify) {
    root["setting"]["certify"] = true;
    root["setting"]["certify_planner"] = set.setting.certify_planner;
    root["setting"]["certify_iterations"] = set.setting.certify_iterations;
    if (set.setting.certify_planner == "RRTstar")
      root["setting"]["certify_nodes"] = set.setting.certify_nodes;
    root["setting"]["certify_time"] = set.setting.certify_time;
  }
  Json tasks = Json::array();
  for (const Task& t : set.tasks) {
    Json obstacles = Json::array();
    for (const Obb& o : t.obstacles) {
      Json rot = Json::array();
      for (int i = 0; i < 3; ++i) rot.push_back(vec_json(o.rotation.row(i).transpose()));
      obstacles.push_back({{"center", vec_json(o.center)},
                           {"half_extents", vec_json(o.half_extents)},
                           {"rotation", rot}});
    }
    Json task = {{"id", t.id},
                 {"obstacles", obstacles},
                 {"start", vec_json(t.start)},
                 {"goal", vec_json(t.goal)}};
    if (t.certificate) {
      Json states = Json::array();
      for (const Config& q : t.certificate->path) states.push_back(vec_json(q));
      task["certificate"] = {{"planner", t.certificate->planner},
                             {"resolution", t.certificate->resolution},
                             {"path", states},
                             {"length", t.certificate->length}};
    }
    tasks.push_back(task);
  }
  root["tasks"] = tasks;
  return root;
}

void save_task_set(const TaskSet& set, const std::string& path) {
  write_file_atomically(path, json_text(to_json(set), 1));
}

TaskSet load_task_set(const std::string& path) {
  const std::string text = read_json_file(path);
  Json root;
  try {
    root = Json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ":" + std::to_string(line_at(text, e.byte)) +
                     ": malformed JSON: " + e.what());
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double (1e999): nlohmann names the literal, not where it is.
    const std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    std::size_t at = std::string::npos;
    if (open != std::string::npos && close > open)
      at = text.find(what.substr(open + 1, close - open - 1));
    throw InputError(path +
                     (at == std::string::npos ? "" : ":" + std::to_string(line_at(text, at + 1))) +
                     ": malformed JSON: a number is too large for a double (" + what + ")");
  }
  const Reader r(path);
  if (!root.is_object()) r.fail("(top)", "expected a JSON object");
  // Not root.value("format", ...): that throws nlohmann's type_error if "format" is not a string.
  const auto format = root.find("format");
  if (format == root.end() || !format->is_string() || *format != "scalempa-tasks") {
    r.fail("format", "expected \"scalempa-tasks\"");
  }
  if (r.number(r.field(root, "", "version"), "version") != 1)
    r.fail("version", "only version 1 is known");
  TaskSet set;
  const Json& robot = r.field(root, "", "robot");
  if (!robot.is_string() || robot.get<std::string>().empty())
    r.fail("robot", "expected a robot name");
  set.robot = robot.get<std::string>();
  const Json& s = r.field(root, "", "setting");
  set.setting.workspace = r.number(r.field(s, "setting", "workspace"), "setting.workspace");
  if (set.setting.workspace < 0 || set.setting.workspace > 1e5)
    r.fail("setting.workspace", "expected 0 to 1e5 (as workload.workspace)");
  constexpr double kMaxInt = std::numeric_limits<int>::max();
  constexpr double kMaxSeed = 9007199254740991.0;  // 2^53 - 1
  set.setting.obstacles =
      static_cast<int>(r.whole(r.field(s, "setting", "obstacles"), "setting.obstacles", kMaxInt));
  set.setting.tasks =
      static_cast<int>(r.whole(r.field(s, "setting", "tasks"), "setting.tasks", kMaxInt));
  set.setting.seed =
      static_cast<std::uint64_t>(r.whole(r.field(s, "setting", "seed"), "setting.seed", kMaxSeed));
  if (s.contains("axis_aligned")) {
    if (!s["axis_aligned"].is_boolean()) r.fail("setting.axis_aligned", "expected true or false");
    set.setting.axis_aligned = s["axis_aligned"].get<bool>();
  }
  if (s.contains("certify")) {
    if (!s["certify"].is_boolean()) r.fail("setting.certify", "expected true or false");
    set.setting.certify = s["certify"].get<bool>();
  }
  if (s.contains("certify_planner")) {
    const Json& p = s["certify_planner"];
    if (!p.is_string() || (p != "RRTstar" && p != "RRTConnect"))
      r.fail("setting.certify_planner", "expected \"RRTstar\" or \"RRTConnect\"");
    set.setting.certify_planner = p.get<std::string>();
  }
  if (s.contains("certify_nodes")) {
    set.setting.certify_nodes =
        static_cast<std::int64_t>(r.whole(s["certify_nodes"], "setting.certify_nodes", 1e9));
  }
  if (s.contains("certify_iterations")) {
    set.setting.certify_iterations = static_cast<std::int64_t>(
        r.whole(s["certify_iterations"], "setting.certify_iterations", 1e9));
  }
  if (s.contains("certify_time")) {
    set.setting.certify_time = r.number(s["certify_time"], "setting.certify_time");
    if (set.setting.certify_time < 0 || set.setting.certify_time > 86400)
      r.fail("setting.certify_time", "expected 0 to 86400 seconds");
  }
  const Json& tasks = r.field(root, "", "tasks");
  if (!tasks.is_array() || tasks.empty()) r.fail("tasks", "expected a non-empty list of tasks");
  if (tasks.size() > 100000) r.fail("tasks", "more than 100000 tasks (as workload.tasks)");
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const std::string tp = "tasks." + std::to_string(i);
    const Json& tj = tasks[i];
    Task t;
    t.id = tj.contains("id") ? static_cast<int>(r.whole(tj["id"], tp + ".id", kMaxInt))
                             : static_cast<int>(i);
    const Json& obs = r.field(tj, tp, "obstacles");
    if (!obs.is_array()) r.fail(tp + ".obstacles", "expected a list");
    if (obs.size() > 100000) r.fail(tp + ".obstacles", "more than 100000 obstacles");
    for (std::size_t k = 0; k < obs.size(); ++k) {
      t.obstacles.push_back(read_obb(r, obs[k], tp + ".obstacles." + std::to_string(k)));
    }
    t.start = read_config(r, r.field(tj, tp, "start"), tp + ".start");
    t.goal = read_config(r, r.field(tj, tp, "goal"), tp + ".goal");
    if (tj.contains("certificate")) {
      t.certificate = read_certificate(r, tj["certificate"], tp + ".certificate");
      if (set.setting.certify && t.certificate->planner != set.setting.certify_planner) {
        r.fail(tp + ".certificate.planner", "is \"" + t.certificate->planner +
                                                "\", the set's setting.certify_planner \"" +
                                                set.setting.certify_planner + "\"");
      }
    } else if (set.setting.certify) {
      r.fail(tp + ".certificate", "missing (setting.certify is true: every task has one)");
    }
    set.tasks.push_back(std::move(t));
  }
  return set;
}

void validate_tasks(const TaskSet& set, const Robot& robot, const std::string& path) {
  if (set.robot != robot.name()) {
    throw InputError(path + ": robot: the tasks are for " + quote_value(set.robot) +
                     ", the config's robot is " + quote_value(robot.name()));
  }
  for (std::size_t i = 0; i < set.tasks.size(); ++i) {
    const Task& t = set.tasks[i];
    for (const auto& [key, q] :
         {std::pair<const char*, const Config*>{"start", &t.start}, {"goal", &t.goal}}) {
      const std::string where = path + ": tasks." + std::to_string(i) + "." + key + ": ";
      if (q->size() != robot.dof()) {
        throw InputError(where + "has " + std::to_string(q->size()) + " values, robot " +
                         robot.name() + " has " + std::to_string(robot.dof()) +
                         " degrees of freedom");
      }
      if (!robot.within_limits(*q)) throw InputError(where + "is outside the joint limits");
      if (config_in_collision(robot, *q, t.obstacles)) throw InputError(where + "is in collision");
    }
    if (t.certificate) {
      std::string key;
      const std::string problem = certificate_problem(t, robot, &key);
      if (!problem.empty()) {
        throw InputError(path + ": tasks." + std::to_string(i) + ".certificate." + key + ": " +
                         problem + " (task id " + std::to_string(t.id) + ")");
      }
    }
  }
}

}  // namespace scalempa
