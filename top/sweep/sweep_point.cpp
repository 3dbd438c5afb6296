#include "top/sweep/sweep_point.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "models/util/atomic_file.h"
#include "models/util/input_error.h"
#include "models/util/json_bounds.h"
#include "top/cli/child_runs.h"
#include "top/sweep/subprocess.h"
#include "top/sweep/sweep_dir.h"
#include "top/sweep/sweep_signals.h"

namespace scalempa {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> read_argv(const std::string& point_dir) {
  const std::string path = (fs::path(point_dir) / "point.json").string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(point_dir + ": not a sweep point folder (no point.json)");
  std::vector<std::string> argv;
  try {
    const auto doc = nlohmann::json::parse(read_json_file(path));
    argv = doc.at("argv").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": argv: not a point.json written by scalempa sweep (" +
                     std::string(e.what()) + ")");
  }
  if (argv.empty() || (argv[0] != "run" && argv[0] != "plan"))
    throw InputError(path + ": argv: must start with run or plan");
  return argv;
}

// Everything the child writes on stderr, until it closes it.
std::string drain(int fd) {
  std::string text;
  char buf[4096];
  while (true) {
    const ssize_t got = ::read(fd, buf, sizeof buf);
    if (got > 0) {
      // Its errors are one line; progress lines before it need not all be kept.
      if (text.size() < (1u << 20)) text.append(buf, static_cast<std::size_t>(got));
    } else if (got == 0 || errno != EINTR) {
      return text;
    }
  }
}

}  // namespace

std::string error_line(const std::string& stderr_text) {
  std::istringstream in(stderr_text);
  std::string line, last, error;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    last = line;
    if (line.rfind("scalempa: error: ", 0) == 0 || line.rfind("scalempa: internal error: ", 0) == 0)
      error = line;
  }
  return error.empty() ? last : error;
}

int run_point(const std::string& dir) {
  std::vector<std::string> argv = read_argv(dir);
  if (point_complete(dir)) return 0;
  std::error_code ec;
  fs::remove(point_error(dir), ec);  // from an earlier failed attempt
  argv.insert(argv.begin(), self_path("sweep point"));
  argv.push_back("--report");
  argv.push_back(point_report(dir));

  std::string err;
  ChildStatus status;
  {
    SweepSignals signals;
    int pipe_fds[2];
    if (::pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error("sweep point: pipe failed");
    const pid_t pid = spawn_child(argv, -1, pipe_fds[1]);
    ::close(pipe_fds[1]);
    err = drain(pipe_fds[0]);
    ::close(pipe_fds[0]);
    status = wait_child(pid);
  }
  // Read once the handlers are back (as for the sweep): a signal that came at any moment is an
  // interrupted point, even one whose report was already complete (it stays: a rerun finds it).
  if (SweepSignals::received() != 0) return 128 + SweepSignals::received();
  if (status.exit_code == 0 && point_complete(dir)) return 0;
  if (const int interrupted = interrupted_status(status)) return interrupted;
  std::string why = error_line(err);
  if (why.empty())
    why = "scalempa " + argv[1] + ": " + describe(status) + " (no error message)";
  else if (status.signal != 0)
    why += " (" + describe(status) + ")";
  write_file_atomically(point_error(dir), one_line(why) + "\n");
  return 1;
}

}  // namespace scalempa
