#include "models/util/output_files.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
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

// Whether the canonical `path` lies under the canonical `folder`.
bool is_inside(const std::string& path, const std::string& folder) {
  if (folder.empty() || path.size() <= folder.size()) return false;
  if (path.compare(0, folder.size(), folder) != 0) return false;
  return folder.back() == '/' || path[folder.size()] == '/';
}

}  // namespace

bool FileIdentity::same_as(const FileIdentity& other) const {
  if (exists && other.exists) return device == other.device && inode == other.inode;
  return !exists && !other.exists && !canonical.empty() && canonical == other.canonical;
}

FileIdentity file_identity(const std::string& path) {
  FileIdentity id;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.device = st.st_dev;
    id.inode = st.st_ino;
  }
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(path, ec), ec);
  id.canonical = ec ? fs::absolute(path).lexically_normal().string() : canonical.string();
  return id;
}

std::string follow_links(const std::string& path, const std::string& shown_as) {
  fs::path p = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p.string();
    std::error_code ec;
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) throw InputError(shown_as + ": cannot read the symbolic link: " + ec.message());
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  throw InputError(shown_as + ": too many levels of symbolic links");
}

std::string flag_and_path(const std::string& flag, const std::string& path) {
  if (flag.empty()) return path;
  return flag + " " + path;
}

OutputFiles::~OutputFiles() {
  if (committed_) return;
  for (const Output& o : outputs_) {
    std::remove(o.temporary.c_str());
    untrack(o.temporary);
  }
}

void OutputFiles::check_against_inputs(const Output& o) const {
  const std::string shown = flag_and_path(o.flag, o.path);
  for (const Input& in : inputs_) {
    const bool same = in.folder ? is_inside(o.identity.canonical, in.identity.canonical)
                                : o.identity.same_as(in.identity);
    if (!same) continue;
    throw InputError(shown + (in.folder ? ": lies inside " : ": is the same file as ") +
                     flag_and_path(in.flag, in.path) +
                     " (an output may not replace a file the same command reads or writes)");
  }
}

void OutputFiles::input(const std::string& flag, const std::string& path) {
  if (path.empty()) return;
  inputs_.push_back({flag, path, file_identity(path), false});
  for (const Output& o : outputs_) check_against_inputs(o);
}

void OutputFiles::input_folder(const std::string& flag, const std::string& folder) {
  if (folder.empty()) return;
  inputs_.push_back({flag, folder, file_identity(folder), true});
  for (const Output& o : outputs_) check_against_inputs(o);
}

std::string OutputFiles::reserve(const std::string& flag, const std::string& path) {
  if (path.empty()) {
    throw InputError((flag.empty() ? std::string("an output") : flag) +
                     ": an output path is empty");
  }
  const std::string shown = flag_and_path(flag, path);
  Output o;
  o.flag = flag;
  o.path = path;
  o.target = follow_links(path, shown);
  o.identity = file_identity(o.target);
  for (const Output& other : outputs_) {
    if (other.identity.same_as(o.identity)) {
      throw InputError(shown + ": is the same file as " + flag_and_path(other.flag, other.path) +
                       " (two outputs of the same command)");
    }
  }
  check_against_inputs(o);
  struct stat st {};
  if (::stat(o.target.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    throw InputError(shown + ": is not a regular file (outputs replace only regular files)");
  }
  const fs::path parent = fs::path(o.target).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw InputError(shown + ": cannot write: the folder " + parent.string() + " does not exist");
  }
  o.temporary = o.target + ".tmp." + std::to_string(::getpid());
  track(o.temporary);
  const int fd = ::open(o.temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    const std::string reason = why();
    untrack(o.temporary);
    throw InputError(shown + ": cannot open for writing: " + reason);
  }
  ::close(fd);
  outputs_.push_back(o);
  return o.temporary;
}

const OutputFiles::Output& OutputFiles::find(const std::string& path) const {
  for (const Output& o : outputs_) {
    if (o.path == path) return o;
  }
  throw std::logic_error("output " + path + " was not reserved");
}

std::string OutputFiles::shown_as(const std::string& path) const {
  const Output& o = find(path);
  return flag_and_path(o.flag, o.path);
}

void OutputFiles::write(const std::string& path, const std::string& content) {
  const Output& o = find(path);
  const std::string shown = flag_and_path(o.flag, o.path);
  const int fd = ::open(o.temporary.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw InputError(shown + ": cannot open for writing: " + why());
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = n < 0 ? why() : "nothing written";
      ::close(fd);
      throw InputError(shown + ": write failed: " + reason);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw InputError(shown + ": write failed: " + why());
}

void OutputFiles::commit() {
  for (const Output& o : outputs_) {
    if (std::rename(o.temporary.c_str(), o.target.c_str()) != 0) {
      throw InputError(flag_and_path(o.flag, o.path) +
                       ": cannot move the finished output into place: " + why());
    }
    untrack(o.temporary);
  }
  committed_ = true;
}

TrackedName::TrackedName(std::string name) : name_(std::move(name)) {
  track(name_);
}

TrackedName::~TrackedName() {
  untrack(name_);
}

void remove_outputs_on_signals() {
  struct sigaction action {};
  action.sa_handler = remove_and_exit;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, s);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &action, nullptr);
}

}  // namespace scalempa
