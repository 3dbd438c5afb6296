#pragma once
// A file written by code whose writes cannot be checked (SystemC's VCD tracer writes through a
// FILE* it never checks, and Debian's libsystemc-dev does not install the header that would
// reach it). That code is given link(), a symbolic link to the write end of a pipe
// (/proc/self/fd/N); a thread copies the pipe into `destination` with every write checked, and
// finish() reports the first failure (a full disk, a file-size limit) as an InputError. The
// link is removed by the destructor, and on SIGINT/SIGTERM/SIGHUP with the outputs.
#include <memory>
#include <string>

#include "models/util/output_files.h"

namespace scalempa {

class PipedFile {
 public:
  // `destination`: the file to fill (created or truncated); `link`: the name of the symbolic link
  // to create (it must not exist); `shown_as`: how error lines name the output.
  PipedFile(const std::string& destination, const std::string& link, std::string shown_as);
  ~PipedFile();
  PipedFile(const PipedFile&) = delete;
  PipedFile& operator=(const PipedFile&) = delete;

  const std::string& link() const { return link_.name(); }
  // Call after the writer has closed the file: waits for the copy to end and throws InputError
  // if any write to `destination` failed.
  void finish();

  struct Copy;  // the state the copying thread shares (defined in the .cpp)

 private:
  TrackedName link_;
  std::string shown_as_;
  std::shared_ptr<Copy> copy_;
  int write_end_ = -1;
  bool finished_ = false;
};

}  // namespace scalempa
