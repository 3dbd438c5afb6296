#include "models/robot/robot_loader.h"

#include <filesystem>

#include "models/config/yaml_loader.h"
#include "models/util/input_error.h"

namespace scalempa {

RobotSpec load_robot_spec(const std::string& name_or_path, const std::string& config_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;  // a name the OS refuses (too long, say) is "no such robot", not a throw
  std::string file = name_or_path;
  if (name_or_path.find('/') == std::string::npos &&
      fs::path(name_or_path).extension() != ".yaml") {
    file = (fs::path(config_dir) / "robots" / (name_or_path + ".yaml")).string();
    if (!fs::is_regular_file(file, ec)) {
      throw InputError("--robot " + name_or_path + ": no such robot (looked for " + file + ")");
    }
  }
  RobotSpec spec;
  YamlLoader::load(file, spec, config_dir);
  return spec;
}

}  // namespace scalempa
