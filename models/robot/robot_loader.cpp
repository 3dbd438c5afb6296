#include "models/robot/robot_loader.h"

#include "models/config/yaml_loader.h"
#include "models/util/input_error.h"

namespace scalempa {

RobotSpec load_robot_spec(const std::string& name_or_path, const std::string& data_dir) {
  // A name on the command line: no file names it, so no config root is searched.
  ConfigReference ref;
  ref.folder = "robots";
  ref.name = name_or_path;
  ref.typed = true;
  ref.data_dir = data_dir;
  const Resolution found = resolve_config(ref);
  if (!found.ok()) {
    throw InputError("--robot " + name_or_path + ": no such robot " +
                     found.not_found_note(ref.folder));
  }
  RobotSpec spec;
  YamlLoader::load(found.path, spec, data_dir);
  return spec;
}

}  // namespace scalempa
