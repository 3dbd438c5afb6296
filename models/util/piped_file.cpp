#include "models/util/piped_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <thread>

#include "models/util/input_error.h"
#include "models/util/signals_blocked.h"

namespace scalempa {

struct PipedFile::Copy {
  int read_end = -1;
  int file = -1;
  std::thread thread;
  // Set by the thread: the first failure ("" if none). Read after the thread is joined.
  std::string error;
  // Set when nobody waits any more: the thread drains the pipe without writing.
  std::atomic<bool> abandoned{false};
};

namespace {

// Copies until end of file. After a failed write it goes on reading (and drops what it reads),
// so the writer never blocks on a full pipe.
void copy_pipe(const std::shared_ptr<PipedFile::Copy>& c) {
  char buf[65536];
  for (;;) {
    const ssize_t got = ::read(c->read_end, buf, sizeof buf);
    if (got == 0) break;
    if (got < 0) {
      if (errno == EINTR) continue;
      if (c->error.empty()) c->error = std::string("read failed: ") + std::strerror(errno);
      break;
    }
    if (!c->error.empty() || c->abandoned) continue;
    for (ssize_t done = 0; done < got;) {
      const ssize_t n = ::write(c->file, buf + done, static_cast<std::size_t>(got - done));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        c->error = std::string("write failed: ") + (n < 0 ? std::strerror(errno) : "no progress");
        break;
      }
      done += n;
    }
  }
  if (::close(c->file) != 0 && c->error.empty())
    c->error = std::string("write failed: ") + std::strerror(errno);
  ::close(c->read_end);
}

}  // namespace

PipedFile::PipedFile(const std::string& destination, const std::string& link, std::string shown_as)
    : link_(link), shown_as_(std::move(shown_as)), copy_(std::make_shared<Copy>()) {
  // Closes what is open, removes the link if made, and throws naming `what` and errno.
  const auto fail = [&](const std::string& what, bool linked) {
    const std::string reason = std::strerror(errno);
    if (linked) ::unlink(link.c_str());
    for (int fd : {copy_->file, copy_->read_end, write_end_})
      if (fd >= 0) ::close(fd);
    throw InputError(shown_as_ + ": " + what + ": " + reason);
  };
  copy_->file = ::open(destination.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (copy_->file < 0) fail("cannot open for writing", false);
  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0) fail("cannot make a pipe", false);
  copy_->read_end = ends[0];
  write_end_ = ends[1];
  if (::symlink(("/proc/self/fd/" + std::to_string(write_end_)).c_str(), link.c_str()) != 0)
    fail("cannot make the link " + link, false);
  // The writer will open the link: it must reach the pipe (it does not without /proc).
  const int probe = ::open(link.c_str(), O_WRONLY | O_CLOEXEC);
  if (probe < 0) fail("cannot reach a pipe through " + link, true);
  ::close(probe);
  // Started with the signals blocked, so the handler that removes the outputs runs on the main
  // thread only.
  SignalsBlocked blocked;
  std::shared_ptr<Copy> c = copy_;
  copy_->thread = std::thread([c] { copy_pipe(c); });
}

void PipedFile::finish() {
  finished_ = true;
  ::close(write_end_);
  write_end_ = -1;
  copy_->thread.join();
  ::unlink(link().c_str());
  if (!copy_->error.empty()) throw InputError(shown_as_ + ": " + copy_->error);
}

PipedFile::~PipedFile() {
  if (finished_) return;
  // An exception on the way: the writer may still hold the pipe open, so the thread is left to
  // drain it (it ends at end of file, or with the process) and nothing waits for it.
  copy_->abandoned = true;
  ::close(write_end_);
  ::unlink(link().c_str());
  copy_->thread.detach();
}

}  // namespace scalempa
