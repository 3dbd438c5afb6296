#pragma once
// The outputs of one command, written whole or not at all. Each output is reserved first (its
// path checked, its temporary file created beside it), so a bad output path fails before any
// work; contents go to the temporaries; commit() renames them all into place. Whatever is not
// committed — after an error, an exception or SIGINT/SIGTERM/SIGHUP — is removed.
//
// Outputs replace only regular files: an existing folder, device, pipe or socket at an output
// path is an error, and is left as it was. A symbolic link at an output path is followed: the
// temporary goes beside the link's final target and the rename replaces that target, so the
// link stays and points at the new content.
//
// Paths are compared as files, not as strings: two names are the same file if they are the same
// device and inode (when the file exists) or resolve to the same canonical path (when it does
// not yet; symbolic links in the folders are resolved too). Two outputs that are the same file,
// or an output that is one of the command's inputs, is an error naming both.
#include <sys/types.h>

#include <string>
#include <vector>

namespace scalempa {

// What a path names, for comparing files by identity.
struct FileIdentity {
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  std::string canonical;  // weakly canonical, symbolic links resolved
  bool same_as(const FileIdentity& other) const;
};
FileIdentity file_identity(const std::string& path);

// `path` with every symbolic link at its end followed (relative targets taken from the link's
// folder); `path` itself if it is no link. Throws InputError (starting with `shown_as`) after 40
// links, as the kernel does.
std::string follow_links(const std::string& path, const std::string& shown_as);

class OutputFiles {
 public:
  OutputFiles() = default;
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  // Names an input file of the command (`flag`: its option, or what it is, e.g. "config"): no
  // output may be the same file. Throws InputError naming both if a reserved one is.
  void input(const std::string& flag, const std::string& path);
  // Names a folder of inputs: no output may lie inside it.
  void input_folder(const std::string& flag, const std::string& folder);

  // Reserves `path`, given by option `flag` (which error lines start with, before the path), and
  // returns its temporary file's name. Throws InputError naming the flag and path if it cannot
  // be an output. `flag` may be empty for an output the command names itself.
  std::string reserve(const std::string& flag, const std::string& path);
  // Writes the whole content of a reserved output to its temporary file; every write is
  // checked (a full disk is an InputError naming the output).
  void write(const std::string& path, const std::string& content);
  // "FLAG PATH" (or "PATH"), as error lines name the reserved output `path`.
  std::string shown_as(const std::string& path) const;
  // Renames every temporary over its target.
  void commit();

 private:
  struct Output {
    std::string flag, path;  // as given
    std::string target;      // `path` with its links followed: what the rename replaces
    std::string temporary;
    FileIdentity identity;
  };
  struct Input {
    std::string flag, path;
    FileIdentity identity;
    bool folder = false;
  };
  const Output& find(const std::string& path) const;
  void check_against_inputs(const Output& o) const;
  std::vector<Output> outputs_;
  std::vector<Input> inputs_;
  bool committed_ = false;
};

// "FLAG PATH", or "PATH" for an empty flag.
std::string flag_and_path(const std::string& flag, const std::string& path);

// A file name (not an output) removed on SIGINT/SIGTERM/SIGHUP like the outputs' temporaries,
// for the life of the object (which removes nothing itself).
class TrackedName {
 public:
  explicit TrackedName(std::string name);
  ~TrackedName();
  TrackedName(const TrackedName&) = delete;
  TrackedName& operator=(const TrackedName&) = delete;
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

// Makes SIGINT, SIGTERM and SIGHUP remove every reserved temporary file and end the process at
// once with status 128 + the signal's number. Call once, early in main().
void remove_outputs_on_signals();

}  // namespace scalempa
