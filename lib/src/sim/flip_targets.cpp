#include "throwkit/sim/flip_targets.hpp"

#include <cmath>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/robot/kinematics.hpp"

namespace throwkit::sim {

ObjectSpec bottle_object(const FlipsetFile& flips, double upright_tol) {
  ObjectSpec o;
  o.kind = ObjectKind::bottle;
  o.bottle = flips.bottle;
  o.bottle_axis = flips.bottle_axis;
  o.upright_tol = upright_tol;
  return o;
}

namespace {

Eigen::Vector3d landing_point(Kinematics& kin, const FlipsetFile& flips, long row) {
  const Eigen::Vector3d tip = kin.position(flips.q[static_cast<std::size_t>(row)]);
  const Eigen::Vector2d e_r = tip.head<2>().normalized();  // flip-solve refuses a tip on the axis
  const double x = flips.land_x[static_cast<std::size_t>(row)] + flips.bottle.height * std::cos(flips.land_pitch);
  const double z = flips.land_z + flips.grip_height + flips.bottle.height * std::sin(flips.land_pitch);
  return {x * e_r.x(), x * e_r.y(), z};
}

}  // namespace

Eigen::Vector3d flip_landing_point(const RobotModel& robot, const FlipsetFile& flips, long row) {
  Kinematics kin(robot);
  return landing_point(kin, flips, row);
}

std::vector<Eigen::Vector3d> flip_targets(const trajectory::TrajectoryFile& file, const FlipsetFile& flips,
                                          const RobotModel& robot, const std::string& flips_path) {
  Kinematics kin(robot);  // once: its solvers are built from the chain
  std::vector<Eigen::Vector3d> out;
  for (std::size_t k = 0; k < file.records.size(); ++k) {
    const trajectory::TrajectoryRecord& r = file.records[k];
    const std::string which = "trajectory " + std::to_string(k) + " (FLIPSET row " + std::to_string(r.row) + ")";
    if (r.row < 0 || r.row >= static_cast<long>(flips.q.size()))
      throw file_error(flips_path, which + ": the FLIPSET has only " + std::to_string(flips.q.size()) + " rows");
    const double off = (r.q_r - flips.q[static_cast<std::size_t>(r.row)]).cwiseAbs().maxCoeff();
    if (!(off <= 1e-6))
      throw file_error(flips_path, which + ": its release configuration differs from the row's by " +
                                       format_printf("%.3g", off) + " rad; it was not planned from this FLIPSET");
    out.push_back(landing_point(kin, flips, r.row));
  }
  return out;
}

}  // namespace throwkit::sim
