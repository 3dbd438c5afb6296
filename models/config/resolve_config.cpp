#include "models/config/resolve_config.h"

#include <cstdlib>
#include <filesystem>
#include <set>

#include "models/util/atomic_file.h"
#include "models/util/input_error.h"

namespace scalempa {
namespace fs = std::filesystem;
namespace {

// Without the error_code a query throws on a name the OS refuses (too long, say).
bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool is_config_root(const fs::path& dir) {
  if (dir.filename() == "configs") return true;
  for (const char* sub : {"robots", "arch", "tech"}) {
    if (is_dir(dir / sub)) return true;
  }
  return false;
}

std::string env_config_dir() {
  const char* dir = std::getenv("SCALEMPA_CONFIG_DIR");
  return dir ? dir : "";
}

// The nearest config root at or above `referrer`'s folder, spelled from `referrer` (relative
// stays relative, with ".." as needed); empty if there is none up to the file system's root.
fs::path config_root_of(const std::string& referrer) {
  const fs::path given = fs::path(referrer).parent_path();
  std::error_code ec;
  fs::path dir = fs::absolute(referrer, ec).parent_path().lexically_normal();
  if (ec) return {};
  fs::path up;
  while (!is_config_root(dir)) {
    const fs::path parent = dir.parent_path();
    if (parent == dir) return {};
    dir = parent;
    up /= "..";
  }
  const fs::path root = (given / up).lexically_normal();
  return root.empty() ? fs::path(".") : root;
}

bool is_name(const std::string& name) {
  return name.find('/') == std::string::npos && fs::path(name).extension() != ".yaml";
}

}  // namespace

std::string data_config_dir() {
  return SCALEMPA_DEFAULT_CONFIG_DIR;
}

std::string default_config_dir() {
  const std::string env = env_config_dir();
  return env.empty() ? data_config_dir() : env;
}

std::string Resolution::looked_list() const {
  std::string s;
  for (const auto& l : looked) s += (s.empty() ? "" : ", ") + cut_value(l);
  return s;
}

std::string Resolution::not_found_note(const std::string& folder) const {
  std::string names;
  for (const auto& n : known) names += (names.empty() ? "" : ", ") + n;
  const std::string kind = folder == "robots" ? "robots"
                           : folder == "arch" ? "architectures"
                           : folder == "tech" ? "technology tables"
                                              : "names";
  return "(" + (names.empty() ? "" : "known " + kind + ": " + names + "; ") + "looked for " +
         looked_list() + ")";
}

namespace {

// The names (NAME for NAME.yaml) in the folders of `looked`, sorted, each once.
std::vector<std::string> names_beside(const std::vector<std::string>& looked) {
  std::set<std::string> names;
  for (const auto& file : looked) {
    std::error_code ec;
    for (auto it = fs::directory_iterator(fs::path(file).parent_path(), ec);
         !ec && it != fs::directory_iterator(); it.increment(ec)) {
      const fs::path p = it->path();
      if (p.extension() == ".yaml" && is_regular_file_quiet(p.string()) &&
          one_line(p.stem().string()) == p.stem().string())
        names.insert(p.stem().string());
    }
  }
  return {names.begin(), names.end()};
}

}  // namespace

Resolution resolve_config(const ConfigReference& ref) {
  Resolution r;
  std::vector<fs::path> tried_abs;
  const auto consider = [&](const fs::path& candidate, const char* rule) {
    if (r.ok()) return;
    std::error_code ec;
    const fs::path abs = fs::absolute(candidate, ec).lexically_normal();
    for (const auto& t : tried_abs)
      if (t == abs) return;  // the same file by another rule (the data dir is the root)
    tried_abs.push_back(abs);
    const std::string shown = candidate.lexically_normal().string();
    r.looked.push_back(shown);
    if (is_regular_file_quiet(candidate.string())) {
      r.path = shown;
      r.found = rule;
    }
  };
  if (!is_name(ref.name)) {
    const fs::path p(ref.name);
    const bool from_cwd = ref.typed || ref.referrer.empty() || p.is_absolute();
    consider(from_cwd ? p : fs::path(ref.referrer).parent_path() / p, "path");
    return r;
  }
  const fs::path file = fs::path(ref.folder) / (ref.name + ".yaml");
  if (!ref.referrer.empty()) {
    const fs::path root = config_root_of(ref.referrer);
    if (!root.empty()) consider(root / file, "config root");
  }
  const std::string env = env_config_dir();
  if (!env.empty()) consider(fs::path(env) / file, "SCALEMPA_CONFIG_DIR");
  consider(fs::path(ref.data_dir) / file, "data dir");
  if (!r.ok()) r.known = names_beside(r.looked);
  return r;
}

}  // namespace scalempa
