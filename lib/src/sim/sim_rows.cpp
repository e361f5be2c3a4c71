#include "throwkit/sim/sim_rows.hpp"

#include <cmath>

namespace throwkit::sim {

namespace {

constexpr double kDeg = 180.0 / M_PI;

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double na = a.norm(), nb = b.norm();
  if (!(na > 0 && nb > 0)) return std::nan("");
  return kDeg * std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

std::vector<std::string> result_columns() {
  return {"throw",      "row",        "trial",      "target_x",   "target_y",   "target_z",   "t_command",
          "t_open",     "t_release_plan", "t_release", "release_lag", "x",        "y",          "z",
          "plan_x",     "plan_y",     "plan_z",     "vx",         "vy",         "vz",         "plan_vx",
          "plan_vy",    "plan_vz",    "plan_dir_tcp_x", "plan_dir_tcp_y", "plan_dir_tcp_z", "finger_axis_z", "speed_ratio", "angle_err_deg", "wx",     "wy",         "wz",
          "plan_wx",    "plan_wy",    "plan_wz",    "cross_x",    "cross_y",    "land_error", "first_hit",
          "rest_x",     "rest_y",     "rest_z",     "settled",    "in_box",     "breach",     "hit_arm",    "tilt_deg",   "upright",    "t_end",      "steps",
          "arm_contact", "arm_contact_t", "arm_contact_geom1", "arm_contact_geom2"};
}

std::vector<double> result_numbers(const TrialResult& r, long row) {
  const ThrowOutcome& o = r.outcome;
  const double nan = std::nan("");
  return {static_cast<double>(r.index), static_cast<double>(row), static_cast<double>(r.trial), r.target.x(),
          r.target.y(), r.target.z(), o.t_command, o.t_open, o.t_release_plan, o.t_release,
          o.t_release - o.t_release_plan, o.p_release.x(), o.p_release.y(), o.p_release.z(), o.p_plan.x(),
          o.p_plan.y(), o.p_plan.z(), o.v_release.x(), o.v_release.y(), o.v_release.z(), o.v_plan.x(), o.v_plan.y(),
          o.v_plan.z(), o.dir_plan_tcp.x(), o.dir_plan_tcp.y(), o.dir_plan_tcp.z(), o.finger_axis_z, o.v_plan.norm() > 0 ? o.v_release.norm() / o.v_plan.norm() : nan,
          angle_deg(o.v_release, o.v_plan), o.w_release.x(), o.w_release.y(), o.w_release.z(), o.w_plan.x(),
          o.w_plan.y(), o.w_plan.z(), o.cross.x(), o.cross.y(), o.land_error, static_cast<double>(o.first_hit),
          o.rest.x(), o.rest.y(), o.rest.z(), o.settled ? 1.0 : 0.0, o.in_box ? 1.0 : 0.0, o.breach ? 1.0 : 0.0, o.hit_arm ? 1.0 : 0.0, kDeg * o.tilt,
          std::isnan(o.tilt) ? nan : (o.upright ? 1.0 : 0.0), o.t_end,
          static_cast<double>(o.steps), o.arm_contact ? 1.0 : 0.0, o.t_arm_contact,
          static_cast<double>(o.arm_contact_geom[0]), static_cast<double>(o.arm_contact_geom[1])};
}

std::vector<Cell> result_cells(const TrialResult& r, long row) {
  const std::vector<double> v = result_numbers(r, row);
  const std::vector<std::string> cols = result_columns();
  std::vector<Cell> c;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string& name = cols[i];
    if (name == "first_hit")
      c.push_back(Cell::of_text(first_hit_name(r.outcome.first_hit)));
    else if (name == "arm_contact_geom1" || name == "arm_contact_geom2")
      c.push_back(r.outcome.arm_contact ? Cell::of_text(r.outcome.arm_contact_name[name.back() - '1']) : Cell());
    else if (name == "arm_contact_t" && std::isnan(v[i]))
      c.emplace_back();
    else if ((name == "upright" || name == "tilt_deg") && std::isnan(v[i]))
      c.emplace_back();  // a ball has no such outcome
    else if (name == "throw" || name == "row" || name == "trial" || name == "steps" || name == "settled" ||
             name == "in_box" || name == "upright" || name == "breach" || name == "hit_arm" || name == "arm_contact")
      c.push_back(Cell::of_integer(static_cast<long long>(v[i])));
    else
      c.push_back(v[i]);
  }
  return c;
}

std::vector<std::string> trace_columns() {
  return {"throw", "trial", "t", "x", "y", "z", "vx", "vy", "vz", "held", "plan_x", "plan_y", "plan_z"};
}

void trace_rows(const TrialResult& r, RowWriter& out) {
  for (const TracePoint& p : r.outcome.trace)
    out.numbers({static_cast<double>(r.index), static_cast<double>(r.trial), p.t, p.pos.x(), p.pos.y(), p.pos.z(),
                 p.vel.x(), p.vel.y(), p.vel.z(), p.held ? 1.0 : 0.0, p.planned.x(), p.planned.y(), p.planned.z()});
}

}  // namespace throwkit::sim
