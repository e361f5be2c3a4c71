#include "throwkit/robot/robot_provenance.hpp"

#include <filesystem>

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

namespace {

std::string value_of(const std::vector<std::pair<std::string, std::string>>& meta, const std::string& key) {
  for (const auto& kv : meta)
    if (kv.first == key) return kv.second;
  return "";
}

// SHA-256 of a file, or "" when it cannot be read.
std::string sha_or_empty(const std::string& path) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::is_regular_file(path, ec)) return "";
  try {
    return sha256_file_hex(path);
  } catch (const Error&) {
    return "";
  }
}

// The recorded file if it still has its SHA-256, else the shipped file of that kind with it.
std::string locate(const std::string& recorded, const std::string& sha, const char* ext) {
  if (sha.empty()) return "";
  if (sha_or_empty(recorded) == sha) return recorded;
  for (const std::string& name : shipped_robots()) {
    const std::string p = share_dir() + "/robots/" + name + ext;
    if (sha_or_empty(p) == sha) return p;
  }
  return "";
}

}  // namespace

RobotSetup robot_for_file(const std::vector<std::pair<std::string, std::string>>& meta, const std::string& file,
                          const std::string& urdf, const std::string& limits, const std::string& base,
                          const std::string& tip) {
  const std::string robot_sha = value_of(meta, "robot_sha256"), limits_sha = value_of(meta, "limits_sha256");
  std::string u = urdf, l = limits;
  if (u.empty() && !robot_sha.empty()) {
    u = locate(value_of(meta, "robot"), robot_sha, ".urdf");
    if (u.empty())
      throw file_error(file, "made for the robot '" + value_of(meta, "robot") + "' (SHA-256 " + robot_sha.substr(0, 12) +
                                 "...), which is neither there nor shipped: give it with --robot");
  }
  if (l.empty() && !limits_sha.empty()) {
    l = locate(value_of(meta, "limits"), limits_sha, ".limits");
    if (l.empty())
      throw file_error(file, "made with the limits profile '" + value_of(meta, "limits") + "' (SHA-256 " +
                                 limits_sha.substr(0, 12) + "...), which is neither there nor shipped: give it with --limits");
  }
  // given files are compared before they are loaded: another robot's chain would fail on its links
  if (!urdf.empty() && !robot_sha.empty()) {
    const std::string mine = sha_or_empty(urdf);
    if (!mine.empty() && mine != robot_sha)
      throw file_error(urdf, "SHA-256 " + mine.substr(0, 16) + "... differs from the " + robot_sha.substr(0, 16) +
                                 "... of the robot " + file + " was made for ('" + value_of(meta, "robot") + "')");
  }
  const std::string b = base.empty() ? value_of(meta, "base") : base, t = tip.empty() ? value_of(meta, "tip") : tip;
  RobotSetup rs = load_robot_with_profile(u, l, b, t);
  if (!robot_sha.empty() && rs.robot.urdf_sha256() != robot_sha)
    throw file_error(rs.robot.urdf_path(), "SHA-256 " + rs.robot.urdf_sha256().substr(0, 16) + "... differs from the " +
                                               robot_sha.substr(0, 16) + "... of the robot " + file + " was made for ('" +
                                               value_of(meta, "robot") + "')");
  const std::string my_limits = sha256_file_hex(rs.limits_path);
  if (!limits_sha.empty() && my_limits != limits_sha)
    throw file_error(rs.limits_path, "SHA-256 " + my_limits.substr(0, 16) + "... differs from the " +
                                         limits_sha.substr(0, 16) + "... of the limits profile " + file +
                                         " was made with ('" + value_of(meta, "limits") + "')");
  return rs;
}

}  // namespace throwkit
