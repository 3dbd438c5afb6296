#pragma once
// The YAML description of a robot (configs/robots/NAME.yaml). A new robot is a new file: a
// drone (a translated box) or a serial arm of revolute joints, given either by URDF-style joint
// origins (xyz, rpy, axis) or by standard DH parameters (d, a, alpha).
#include <string>
#include <vector>

#include "models/config/visitor.h"

namespace scalempa {

// Lengths of a robot description (m, or workspace units for the drone) and angles (rad): wide
// enough for any real robot, narrow enough that kinematics and grids stay finite and bounded.
inline Range length_range() {
  return between(-1000, 1000);
}
inline Range angle_range() {
  return between(-100, 100);
}

struct PoseSpec {
  std::vector<double> xyz{0, 0, 0};
  std::vector<double> rpy{0, 0, 0};  // fixed-axis roll, pitch, yaw as in URDF

  template <class V>
  void visit(V& v) {
    v.numbers("xyz", xyz, 3, length_range(), "translation");
    v.numbers("rpy", rpy, 3, angle_range(), "roll, pitch, yaw (rad)");
  }
};

struct DhSpec {
  double d = 0, a = 0, alpha = 0, theta_offset = 0;

  template <class V>
  void visit(V& v) {
    v.number("d", d, length_range(), "offset along the previous z");
    v.number("a", a, length_range(), "length along the new x");
    v.number("alpha", alpha, angle_range(), "twist about the new x (rad)");
    v.number("theta_offset", theta_offset, angle_range(), "added to the joint angle (rad)");
  }
};

struct JointSpec {
  std::string name;
  PoseSpec origin;                    // urdf convention
  std::vector<double> axis{0, 0, 1};  // urdf convention
  DhSpec dh;                          // dh convention
  std::vector<double> limits{-3.141592653589793, 3.141592653589793};

  template <class V>
  void visit(V& v) {
    v.text("name", name, {}, "joint name");
    v.section("origin", origin);
    v.numbers("axis", axis, 3, between(-1e3, 1e3), "rotation axis in the joint frame");
    v.section("dh", dh);
    v.numbers("limits", limits, 2, between(-4 * 3.141592653589793, 4 * 3.141592653589793),
              "lower and upper limit (rad; at most two turns either way)");
    v.check(limits.size() == 2 && limits[0] < limits[1], "limits",
            "lower limit must be below upper");
    v.check(axis.size() == 3 && axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2] > 1e-12,
            "axis", "rotation axis must be non-zero");
  }
};

// A point fixed in one of the robot's frames: 0 = base, i = after joint i, joints+1 = tool.
struct LinkPointSpec {
  int frame = 0;
  std::vector<double> offset{0, 0, 0};

  template <class V>
  void visit(V& v) {
    v.integer("frame", frame, between(0, 64), "frame index (0 base, i after joint i, n+1 tool)");
    v.numbers("offset", offset, 3, length_range(), "point in that frame");
  }
};

// A link enclosed by an OBB around the segment from `from` to `to`: the box's long axis runs
// along the segment, extended by `radius` beyond both ends, with a square cross-section of half
// width `radius`.
struct LinkSpec {
  std::string name;
  LinkPointSpec from, to;
  double radius = 0.05;

  template <class V>
  void visit(V& v) {
    v.text("name", name, {}, "link name");
    v.section("from", from);
    v.section("to", to);
    v.number("radius", radius, between(1e-4, 1000),
             "half width of the box and padding past the ends");
  }
};

struct BlockSpec {
  std::vector<double> size{1, 1, 1};

  template <class V>
  void visit(V& v) {
    v.numbers("size", size, 3, between(1e-4, 1e5), "full size along x, y, z");
  }
};

struct BoxSpec {
  std::vector<double> center{0, 0, 0};
  std::vector<double> half_extents{0, 0, 0};

  template <class V>
  void visit(V& v) {
    v.numbers("center", center, 3, length_range(), "box centre");
    v.numbers("half_extents", half_extents, 3, between(0, 1000), "half extents (all 0: no box)");
  }
};

// How task generation fills this robot's environment.
struct EnvironmentSpec {
  std::string placement = "workspace";        // workspace: the drone's cube; reach: the arm's reach
  std::vector<BlockSpec> blocks;              // obstacle j takes blocks[j % n] if not empty
  std::vector<double> size_range{0.05, 0.2};  // otherwise each full size uniform in this range
  BoxSpec keep_out;                           // no obstacle may overlap this box (the arm's base)
  double reach = 0;                           // 0: the sum of the chain's link lengths
  double min_z = -1e9;                        // no obstacle centre below this height (a table top)
  double clearance = 0;                       // starts and goals keep this far from every obstacle

  template <class V>
  void visit(V& v) {
    v.text("placement", placement, {"workspace", "reach"}, "where obstacle centres are drawn");
    v.list("blocks", blocks);
    v.numbers("size_range", size_range, 2, between(1e-4, 1000), "full obstacle size range");
    v.section("keep_out", keep_out);
    v.number("reach", reach, between(0, 1000), "radius of the placement ball around frame 1");
    v.number("min_z", min_z, between(-1e9, 1e9), "lowest obstacle centre height");
    v.number("clearance", clearance, between(0, 1e4), "start/goal distance from obstacles");
    v.check(size_range.size() == 2 && size_range[0] <= size_range[1], "size_range",
            "minimum size must not exceed maximum");
  }
};

struct RobotSpec {
  std::string name;
  std::string kind = "serial";                       // drone | serial
  std::string convention = "urdf";                   // urdf | dh (serial only)
  std::vector<double> body_half_extents{1, 1, 0.5};  // drone only
  PoseSpec base;
  std::vector<JointSpec> joints;
  PoseSpec tool;
  std::vector<LinkSpec> links;
  EnvironmentSpec environment;

  template <class V>
  void visit(V& v) {
    v.text("name", name, {}, "robot name");
    v.text("kind", kind, {"drone", "serial"}, "drone: translated box; serial: revolute arm");
    v.text("convention", convention, {"urdf", "dh"}, "how joints are given");
    v.numbers("body_half_extents", body_half_extents, 3, between(1e-4, 1e5),
              "drone body half size");
    v.section("base", base);
    v.list("joints", joints);
    v.section("tool", tool);
    v.list("links", links);
    v.section("environment", environment);
    v.check(!name.empty(), "name", "a robot needs a name");
    if (kind == "serial") {
      v.check(!joints.empty() && joints.size() <= 8, "joints",
              "a serial robot needs 1 to 8 joints");
      v.check(!links.empty(), "links", "a robot needs at least one link OBB (it has zero links)");
      for (const auto& l : links) {
        const int max_frame = static_cast<int>(joints.size()) + 1;
        v.check(l.from.frame <= max_frame && l.to.frame <= max_frame, "links",
                "link '" + l.name + "' names a frame beyond the tool frame " +
                    std::to_string(max_frame));
      }
    }
  }
};

}  // namespace scalempa
