#include "top/cli/child_runs.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <thread>

#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "models/util/json_bounds.h"

namespace scalempa {

std::string self_path(const std::string& who) {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) throw InputError(who + ": cannot find its own program (/proc/self/exe)");
  buf[n] = '\0';
  return buf;
}

nlohmann::ordered_json run_child(const std::string& who, const std::string& command,
                                 const std::string& report) {
  if (std::system((command + " > /dev/null").c_str()) != 0)
    throw InputError(who + ": failed: " + command);
  return nlohmann::ordered_json::parse(read_json_file(report));
}

namespace {

// Calls task(i) for every i < n on up to `jobs` threads. Each worker thread only waits for its
// child process; results land in their own slots, so nothing depends on which finished first.
template <class Task>
void for_each_in_parallel(std::size_t n, int jobs, Task task) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) task(i);
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
}

}  // namespace

std::vector<std::string> run_commands(const std::string& who,
                                      const std::vector<std::string>& commands, int jobs) {
  std::vector<std::string> errors(commands.size());
  for_each_in_parallel(commands.size(), jobs, [&](std::size_t i) {
    if (std::system((commands[i] + " > /dev/null").c_str()) != 0)
      errors[i] = who + ": failed: " + commands[i];
  });
  return errors;
}

std::vector<nlohmann::ordered_json> run_children(const std::string& who,
                                                 const std::vector<ChildRun>& runs, int jobs,
                                                 std::vector<std::string>* errors) {
  std::vector<nlohmann::ordered_json> results(runs.size());
  errors->assign(runs.size(), "");
  for_each_in_parallel(runs.size(), jobs, [&](std::size_t i) {
    try {
      results[i] = run_child(who, runs[i].command, runs[i].report);
    } catch (const std::exception& e) {
      (*errors)[i] = e.what();
    }
  });
  return results;
}

ScratchDir::ScratchDir(const std::string& who)
    : path_(std::filesystem::temp_directory_path() /
            ("scalempa-" + who + "-" + std::to_string(::getpid()))) {
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace scalempa
