// Fuzz.TaskSetsInProcess: a generated task-set file mutated, then load_task_set +
// validate_tasks, each batch of cases in a forked child (fuzz_harness.h has the rules a case
// must keep).
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <typeinfo>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.h"
#include "fuzz_harness.h"
#include "models/util/input_error.h"
#include "models/workload/task_set.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;
using namespace cli_harness;
using namespace fuzz;

// The task-set cases, pure functions of the case index.

struct TaskCase {
  int robot = 0;
  std::string text;
  std::string desc;
};

TaskCase make_task_case(int i) {
  static const std::vector<std::string> raws = json_raw_values();
  Rng rng(kSeed ^ 0x7A5C5ull, static_cast<std::uint64_t>(i));
  TaskCase c;
  c.robot = static_cast<int>(rng.below(4));
  const RobotInputs& in = inputs()[static_cast<std::size_t>(c.robot)];
  if (rng.chance(0.7)) {
    const Mutated m = mutate_tree(
        rng, in.tasks, raws, [](const Json& j) { return j.dump(1); }, false);
    c.text = m.text;
    c.desc = in.name + " task set, " + m.desc;
    if (rng.chance(0.2)) {
      std::string d;
      c.text = mutate_text(rng, c.text, d);
      c.desc += "then " + d;
    }
  } else {
    std::string d;
    c.text = mutate_text(rng, in.tasks.dump(1), d);
    c.desc = in.name + " task set text, " + d;
  }
  return c;
}

TEST_F(Fuzz, TaskSetsInProcess) {
  (void)inputs();
  const TempDir dir("scalempa-fuzz-tasks");
  const double start = now_s();
  const auto results = run_isolated(kTaskCases, [&](int i) -> Outcome {
    const TaskCase c = make_task_case(i);
    const RobotInputs& in = inputs()[static_cast<std::size_t>(c.robot)];
    const std::string path = dir.write("tasks-" + std::to_string(i) + ".json", c.text);
    Outcome out;
    try {
      const TaskSet set = load_task_set(path);
      validate_tasks(set, *in.robot, path);
      out = {0, ""};
    } catch (const InputError& e) {
      out = judge_input_error(e.what(), {path});
    } catch (const std::exception& e) {
      out = {2, std::string("not an InputError: ") + typeid(e).name() + ": " + printable(e.what())};
    } catch (...) {
      out = {2, "an exception that is not a std::exception"};
    }
    std::error_code ec;
    fs::remove(path, ec);
    return out;
  });
  report(
      "task sets in process", results,
      [&](int i) {
        const TaskCase c = make_task_case(i);
        const fs::path saved = failure_dir() / ("tasks-" + std::to_string(i) + ".json");
        std::ofstream(saved, std::ios::binary) << c.text;
        return c.desc + "\n  input saved: " + saved.string() + " (scalempa plan configs/" +
               inputs()[static_cast<std::size_t>(c.robot)].name + ".yaml --tasks " +
               saved.string() + " --planner grid --report /tmp/r.json)";
      },
      now_s() - start);
}

}  // namespace
}  // namespace scalempa
