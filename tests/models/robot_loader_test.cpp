// Loading robot descriptions: a robot file's errors name the file, the line and the key.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "models/robot/robot.h"
#include "models/robot/robot_loader.h"
#include "models/util/input_error.h"

namespace scalempa {
namespace {

// ---------------------------------------------------------------------------------------------
// Loading errors

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream out(path);
  out << text;
  return path;
}

std::string load_error(const std::string& path) {
  try {
    load_robot_spec(path, SCALEMPA_CONFIGS);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RobotLoader, ZeroLinksRejectedNamingFileAndKey) {
  const std::string body =
      "name: no_links\n"
      "kind: serial\n"
      "convention: urdf\n"
      "joints:\n"
      "  - {name: j1, origin: {xyz: [0, 0, 0.1]}, axis: [0, 0, 1], limits: [-1, 1]}\n";
  for (const std::string& links : {std::string("links: []\n"), std::string()}) {
    const std::string path = write_temp("scalempa_robot_zero_links.yaml", body + links);
    const std::string message = load_error(path);
    ASSERT_FALSE(message.empty()) << "a robot with zero links was accepted";
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("links"), std::string::npos) << message;
    if (!links.empty()) {
      EXPECT_EQ(message.rfind(path + ":6: links: ", 0), 0u) << message;
    }
  }
  // The same robot built directly from a spec is refused too.
  RobotSpec spec = load_robot_spec("viperx300", SCALEMPA_CONFIGS);
  spec.links.clear();
  EXPECT_THROW(Robot::from_spec(spec), InputError);
}

TEST(RobotLoader, UnknownKeyRejectedNamingKeyAndLine) {
  const std::string head =
      "name: typo\n"
      "kind: serial\n"
      "joints:\n";
  const std::string joint = "  - {name: j1, axis: [0, 0, 1], limits: [-1, 1]}\n";
  const std::string links = "links:\n  - {name: l1, from: {frame: 0}, to: {frame: 1}}\n";
  {
    const std::string path =
        write_temp("scalempa_robot_unknown_key.yaml", head + joint + links + "colour: red\n");
    const std::string message = load_error(path);
    EXPECT_NE(message.find(path + ":7: colour: unknown key"), std::string::npos) << message;
  }
  {
    const std::string path =
        write_temp("scalempa_robot_unknown_nested_key.yaml",
                   head + "  - {name: j1, axiss: [0, 0, 1], limits: [-1, 1]}\n" + links);
    const std::string message = load_error(path);
    EXPECT_NE(message.find(path + ":4: joints.0.axiss: unknown key"), std::string::npos) << message;
  }
  {
    // Without the typo the file loads.
    const std::string path = write_temp("scalempa_robot_ok.yaml", head + joint + links);
    EXPECT_EQ(load_error(path), "");
    EXPECT_EQ(Robot::from_spec(load_robot_spec(path, SCALEMPA_CONFIGS)).dof(), 1);
  }
}

}  // namespace
}  // namespace scalempa
