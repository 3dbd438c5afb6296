#pragma once
// Where a file that a config names is found: the one place named references are resolved (the
// robot, the architecture, its technology table, and the shipped configs the benchmarks start
// from), so a copy of configs/ used from that copy loads its own files.
//
// A name (no '/', not ending in .yaml) of kind FOLDER (robots, arch, tech) is the first of
//   1. ROOT/FOLDER/NAME.yaml, ROOT the nearest config root at or above the folder of the file
//      that names it: a folder named `configs`, or one holding a robots/, arch/ or tech/ folder;
//      a name given by --set is taken as if written in the top config file;
//   2. $SCALEMPA_CONFIG_DIR/FOLDER/NAME.yaml (if the variable is set and not empty);
//   3. DATA/FOLDER/NAME.yaml, DATA the build's data folder (the source tree's configs/).
// A path (holding '/' or ending in .yaml) is taken from the folder of the file that names it, or
// from the working directory when typed on the command line (--set, --robot), and nowhere else.
#include <string>
#include <vector>

namespace scalempa {

// The build's data folder of configs (the source tree's configs/): the last place looked.
std::string data_config_dir();

// The folder commands that pick shipped configs themselves (bench-sim, bench-planners,
// evaluate) take them from: $SCALEMPA_CONFIG_DIR if set and not empty, else data_config_dir().
std::string default_config_dir();

struct ConfigReference {
  std::string folder;    // the kind's folder in a config root: "robots", "arch", "tech" ("" = root)
  std::string name;      // as written: a name ("drone") or a path ("arms/vx.yaml")
  std::string referrer;  // the file naming it; empty: nothing (a name on the command line)
  bool typed = false;    // typed on the command line: a path is the working directory's
  std::string data_dir = data_config_dir();
};

struct Resolution {
  std::string path;                 // the file found, spelled from the referrer's path; "" if none
  std::string found;                // which rule found it: path, config root, SCALEMPA_CONFIG_DIR,
                                    // data dir
  std::vector<std::string> looked;  // every place tried, in order
  bool ok() const { return !path.empty(); }
  std::vector<std::string> known;  // a name not found: the names the folders looked in hold
  // "a, b, c": the places tried, for an error message.
  std::string looked_list() const;
  // "(known robots: a, b; looked for x, y)": why a name was not found, for an error message.
  std::string not_found_note(const std::string& folder) const;
};

Resolution resolve_config(const ConfigReference& ref);

// A file loaded into a run config: what it supplied (the key that named it, or "config" for the
// top file), where it was (as resolved), who named it and which rule found it.
struct ConfigSource {
  std::string role;
  std::string path;
  std::string named_by;  // "configs/drone.yaml:10", "--set architecture=scalempa-p4", ...
  std::string found;
};
using ConfigSources = std::vector<ConfigSource>;

}  // namespace scalempa
