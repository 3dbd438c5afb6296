#include "models/util/output_files.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

#include "models/util/signals_blocked.h"

#include "models/util/input_error.h"

namespace scalempa {
namespace fs = std::filesystem;
namespace {

// The temporaries a signal handler must remove. A signal handler can reach nothing but static
// storage, so this is the one process-wide table of the program; it holds fixed-size names (a
// handler may not allocate) and is written only outside handlers, with the signals blocked.
constexpr int kMaxTemporaries = 64;
constexpr std::size_t kMaxName = 4096;
char g_temporaries[kMaxTemporaries][kMaxName];
volatile std::sig_atomic_t g_count = 0;

void track(const std::string& name) {
  SignalsBlocked blocked;
  if (g_count >= kMaxTemporaries || name.size() >= kMaxName)
    throw InputError(name + ": too many outputs or too long a path");
  std::memcpy(g_temporaries[g_count], name.c_str(), name.size() + 1);
  g_count = g_count + 1;
}

void untrack(const std::string& name) {
  SignalsBlocked blocked;
  for (int i = 0; i < g_count; ++i) {
    if (name == g_temporaries[i]) {
      std::memcpy(g_temporaries[i], g_temporaries[g_count - 1], kMaxName);
      g_count = g_count - 1;
      return;
    }
  }
}

extern "C" void remove_and_exit(int sig) {
  for (int i = 0; i < g_count; ++i) ::unlink(g_temporaries[i]);
  ::_exit(128 + sig);
}

std::string why() {
  return std::strerror(errno);
}

}  // namespace

OutputFiles::~OutputFiles() {
  if (committed_) return;
  for (const Output& o : outputs_) {
    std::remove(o.temporary.c_str());
    untrack(o.temporary);
  }
}

std::string OutputFiles::reserve(const std::string& path, const std::string& suffix) {
  if (path.empty()) throw InputError("an output path is empty");
  for (const Output& o : outputs_) {
    if (o.target == path) throw InputError(path + ": named as two outputs of the same command");
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    throw InputError(path + ": is not a regular file (outputs replace only regular files)");
  }
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw InputError(path + ": cannot write: the folder " + parent.string() + " does not exist");
  }
  const std::string temporary = path + ".tmp." + std::to_string(::getpid()) + suffix;
  track(temporary);
  std::ofstream probe(temporary, std::ios::binary | std::ios::trunc);
  if (!probe) {
    const std::string reason = why();
    untrack(temporary);
    throw InputError(path + ": cannot open for writing: " + reason);
  }
  outputs_.push_back({path, temporary});
  return temporary;
}

const OutputFiles::Output& OutputFiles::find(const std::string& path) const {
  for (const Output& o : outputs_) {
    if (o.target == path) return o;
  }
  throw std::logic_error("output " + path + " was not reserved");
}

void OutputFiles::write(const std::string& path, const std::string& content) {
  const Output& o = find(path);
  std::ofstream out(o.temporary, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.flush();
  if (!out) throw InputError(path + ": write failed: " + why());
}

void OutputFiles::commit() {
  for (const Output& o : outputs_) {
    if (std::rename(o.temporary.c_str(), o.target.c_str()) != 0) {
      throw InputError(o.target + ": cannot move the finished output into place: " + why());
    }
    untrack(o.temporary);
  }
  committed_ = true;
}

void remove_outputs_on_signals() {
  struct sigaction action {};
  action.sa_handler = remove_and_exit;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, s);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &action, nullptr);
}

}  // namespace scalempa
