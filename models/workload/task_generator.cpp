#include "models/workload/task_generator.h"

#include <algorithm>
#include <cmath>

#include "models/geometry/sat.h"
#include "models/util/input_error.h"
#include "models/util/rng.h"

namespace scalempa {
namespace {

Config random_config(const Robot& robot, Rng& rng) {
  Config q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) q[i] = rng.uniform(robot.lower()[i], robot.upper()[i]);
  return q;
}

Vec3 obstacle_size(const EnvironmentSpec& env, int index, Rng& rng) {
  if (!env.blocks.empty()) {
    return spec_vec3(env.blocks[static_cast<std::size_t>(index) % env.blocks.size()].size);
  }
  Vec3 s;
  for (int k = 0; k < 3; ++k) s[k] = rng.uniform(env.size_range[0], env.size_range[1]);
  return s;
}

// False if `max_tries` draws found no centre (min_z above the reach ball never finds one).
bool obstacle_center(const Robot& robot, Rng& rng, int max_tries, Vec3* center) {
  const EnvironmentSpec& env = robot.spec().environment;
  if (env.placement == "workspace") {
    const double h = 0.5 * robot.workspace_side();
    *center = Vec3(rng.uniform(-h, h), rng.uniform(-h, h), rng.uniform(-h, h));
    return true;
  }
  // Uniform in the reach ball (rejection from the enclosing cube), above min_z.
  const double r = robot.reach();
  const Vec3 c = robot.reach_center();
  for (int i = 0; i < max_tries; ++i) {
    const Vec3 d(rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-r, r));
    if (d.squaredNorm() <= r * r && c.z() + d.z() >= env.min_z) {
      *center = c + d;
      return true;
    }
  }
  return false;
}

std::string describe(const Robot& robot, const GeneratorOptions& o) {
  std::string s = "robot " + robot.name() + ", " + std::to_string(o.obstacles) + " obstacles";
  if (robot.is_drone()) s += ", workspace " + std::to_string(robot.workspace_side());
  return s + ", seed " + std::to_string(o.seed);
}

}  // namespace

Mat3 random_rotation(Rng& rng) {
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double tau = 6.283185307179586;
  const Eigen::Quaterniond q(b * std::cos(tau * u3), a * std::sin(tau * u2), a * std::cos(tau * u2),
                             b * std::sin(tau * u3));
  return q.normalized().toRotationMatrix();
}

TaskSet generate_tasks(const Robot& robot, const GeneratorOptions& o) {
  return generate_tasks(
      robot, o, [](const Task&, int) {}, true);
}

TaskSet generate_tasks(const Robot& robot, const GeneratorOptions& o,
                       const std::function<void(const Task&, int)>& each, bool keep) {
  TaskSet set;
  set.robot = robot.name();
  set.setting = generator_setting(robot, o);
  for (int t = 0; t < o.tasks; ++t) {
    Task task = generate_task(robot, o, t);
    each(task, t + 1);
    if (keep) set.tasks.push_back(std::move(task));
  }
  return set;
}

TaskSetting generator_setting(const Robot& robot, const GeneratorOptions& o) {
  TaskSetting s;
  s.workspace = robot.is_drone() ? robot.workspace_side() : 0.0;
  s.obstacles = o.obstacles;
  s.tasks = o.tasks;
  s.seed = o.seed;
  s.axis_aligned = o.axis_aligned;
  return s;
}

Task generate_task(const Robot& robot, const GeneratorOptions& o, int t) {
  const EnvironmentSpec& env = robot.spec().environment;
  Obb keep_out;
  keep_out.center = spec_vec3(env.keep_out.center);
  keep_out.half_extents = spec_vec3(env.keep_out.half_extents);
  const bool has_keep_out = (keep_out.half_extents.array() > 0).all();
  Rng rng(derive_seed(o.seed, static_cast<std::uint64_t>(t)));
  Task task;
  task.id = t;
  for (int j = 0; j < o.obstacles; ++j) {
    const Vec3 size = obstacle_size(env, j, rng);
    int tries = 0;
    for (;; ++tries) {
      if (tries >= o.max_tries) {
        throw KeyError("workload.obstacles",
                       "task " + std::to_string(t) + ": no place for obstacle " +
                           std::to_string(j) + " clear of the keep-out box in " +
                           std::to_string(o.max_tries) + " tries (" + describe(robot, o) + ")");
      }
      Obb box;
      if (!obstacle_center(robot, rng, o.max_tries, &box.center)) {
        throw KeyError("robot.environment.min_z",
                       "task " + std::to_string(t) + ": no centre for obstacle " +
                           std::to_string(j) + " within reach above min_z " +
                           std::to_string(env.min_z) + " in " + std::to_string(o.max_tries) +
                           " tries (" + describe(robot, o) + ")");
      }
      box.half_extents = 0.5 * size;
      box.rotation = o.axis_aligned ? Mat3::Identity() : random_rotation(rng);
      if (has_keep_out && obb_overlap(box, keep_out)) continue;
      task.obstacles.push_back(box);
      break;
    }
  }
  // A draw tests every link against every obstacle (at most: the test stops at a collision).
  // Bounding the tests rather than the time keeps the rejection deterministic: the same setting
  // is rejected on every host.
  const double tests_per_draw =
      std::max(1.0, static_cast<double>(robot.link_count()) * task.obstacles.size());
  const double test_draws = std::floor(kMaxStartGoalTests / tests_per_draw);
  const bool tests_bind = test_draws < o.max_tries;
  const int draws = tests_bind ? static_cast<int>(test_draws) : o.max_tries;
  for (Config* q : {&task.start, &task.goal}) {
    int tries = 0;
    do {
      if (tries++ >= draws) {
        const std::string bound =
            tests_bind
                ? " (the most " + std::to_string(static_cast<long long>(kMaxStartGoalTests)) +
                      " collision tests allow with " + std::to_string(task.obstacles.size()) +
                      " obstacles; workload.max_tries is " + std::to_string(o.max_tries) + ")"
                : "";
        throw KeyError("workload.obstacles", "task " + std::to_string(t) + ": no collision-free " +
                                                 (q == &task.start ? "start" : "goal") +
                                                 " found in " + std::to_string(draws) + " tries" +
                                                 bound + "; the setting is too cluttered (" +
                                                 describe(robot, o) + ")");
      }
      *q = random_config(robot, rng);
    } while (config_in_collision(robot, *q, task.obstacles, env.clearance));
  }
  return task;
}

}  // namespace scalempa
