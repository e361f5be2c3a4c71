#include "throwkit/robot/robot_provenance.hpp"

#include "throwkit/core/error.hpp"
#include "throwkit/io/sha256.hpp"

namespace throwkit {

tkb::Provenance robot_provenance(const RobotModel& robot, const std::string& limits_path) {
  tkb::Provenance p;
  p.robot = robot.urdf_path();
  p.robot_sha256 = robot.urdf_sha256();
  p.limits = limits_path;
  p.limits_sha256 = sha256_file_hex(limits_path);
  p.base = robot.base_link();
  p.tip = robot.tip_link();
  return p;
}

void require_made_for(const tkb::File& f, const RobotModel& robot) {
  const std::string sha = f.meta("robot_sha256").value_or("");
  if (!sha.empty() && sha != robot.urdf_sha256())
    throw file_error(f.path(), "made for another robot: its URDF '" + f.meta("robot").value_or("?") +
                                   "' has SHA-256 " + sha.substr(0, 12) + "..., the robot given has " +
                                   robot.urdf_sha256().substr(0, 12) + "... (" + robot.urdf_path() + ")");
  const std::string base = f.meta("base").value_or(""), tip = f.meta("tip").value_or("");
  if ((!base.empty() && base != robot.base_link()) || (!tip.empty() && tip != robot.tip_link()))
    throw file_error(f.path(), "made for the chain " + base + " -> " + tip + ", the robot given has " +
                                   robot.base_link() + " -> " + robot.tip_link());
}

}  // namespace throwkit
