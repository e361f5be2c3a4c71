#include "throwkit/flip/flipset.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/parse_number.hpp"
#include "throwkit/flip/flipset_schema.hpp"
#include "throwkit/io/provenance.hpp"
#include "throwkit/io/schema.hpp"
#include "throwkit/io/tkb.hpp"
#include "throwkit/robot/robot_provenance.hpp"

namespace throwkit {

namespace {

std::string join(const Eigen::VectorXd& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? "," : "") + format_double(v[i]);
  return s;
}

std::string join(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v[i]);
  return s;
}

// "x", "-y", ... for a unit axis, else "X,Y,Z".
std::string axis_text(const Eigen::Vector3d& a) {
  for (int i = 0; i < 3; ++i)
    for (double sign : {1.0, -1.0})
      if (a == Eigen::Vector3d::Unit(i) * sign) return std::string(sign < 0 ? "-" : "") + "xyz"[i];
  return join(a);
}

}  // namespace

void write_flipset(const std::string& path, const RobotModel& robot, const FlipOptions& o, const FlipsetRun& run,
                   const std::vector<FlipSolution>& solutions) {
  const int dof = robot.dof();
  const std::vector<std::string> cols = flip_columns(dof);
  std::vector<double> table, release;
  long rows = 0;
  for (const auto& s : solutions) {
    if (!s.feasible) continue;
    const std::vector<double> r = flip_row(s);
    table.insert(table.end(), r.begin(), r.end());
    release.insert(release.end(), {s.plane.r, s.plane.z, s.plane.theta});
    ++rows;
  }
  tkb::SchemaWriter w(flipset_schema());
  tkb::Provenance prov = robot_provenance(robot, run.limits_path);
  prov.tool = "flip-solve";
  prov.command = run.command;
  tkb::add_provenance(w, prov);
  w.set_meta("dof", static_cast<long>(dof));
  w.set_meta("rows", rows);
  w.set_meta("configurations", static_cast<long>(solutions.size()));
  w.set_meta("units", "q rad, dq rad/s, v_r v_z m/s, omega rad/s, flight_time s, land_x land_z m, "
                      "peak_dq_ratio 1, cart_speed m/s");
  w.set_meta("configurations_mode", run.q ? "q" : "grid");
  if (run.q) {
    w.set_meta("q", join(*run.q));
  } else {
    w.set_meta("grid_joints", join(run.grid_joints));
    w.set_meta("grid_step", run.grid_step);
    w.set_meta("base_q", join(run.base_q));
  }
  w.set_meta("land_z", o.land_z);
  w.set_meta("land_pitch", o.land_pitch);
  w.set_meta("land_x", o.land_x ? format_double(*o.land_x) : std::string("free"));
  w.set_meta("turn", flip_turn_name(o.turn));
  w.set_meta("grip_height", o.grip_height());
  w.set_meta("lp", flip_lp_name(o.lp));
  w.set_meta("pinv_solver", pinv_solver_name(o.pinv_solver));
  w.set_meta("vz_grid", o.vz_grid);
  w.set_meta("vz_tol", o.vz_tol);
  w.set_meta("flight_model", o.point_mass ? "point" : "com");
  w.set_meta("cart_speed_limit", o.cart_speed_limit);
  w.set_meta("cart_rot_limit", o.cart_rot_limit);
  w.set_meta("cart_speed_max", o.cart_speed_max);
  w.set_meta("cart_rot_speed_max", o.cart_rot_speed_max);
  w.set_meta("release_impulse", o.release_force.has_value());
  if (o.release_force) {
    const BottleForce& f = *o.release_force;
    w.set_meta("release_force", join(Eigen::Vector2d(f.fx, f.fy).eval()));
    w.set_meta("release_duration", f.duration);
    w.set_meta("release_node", f.node);
  }
  const BottleParams& b = o.bottle;
  w.set_meta("bottle", "m1=" + format_double(b.m1) + " m2=" + format_double(b.m2) + " length=" +
                           format_double(b.length) + " height=" + format_double(b.height) +
                           " radius=" + format_double(b.radius));
  w.set_meta("gravity", b.gravity);
  w.set_meta("bottle_axis", axis_text(o.bottle_axis));
  w.set_meta("max_axis_tilt", o.max_axis_tilt);
  w.set_meta("plane", "vertical plane through the base z axis and the tip; x = r outward, y = z up");
  w.add_array<double>("flips", table.data(), {rows, static_cast<int64_t>(cols.size())}, cols);
  // Release point and bottle pitch in the throwing plane, for bottle-sim --state.
  w.add_array<double>("release", release.data(), {rows, 3}, {"r", "z", "theta"});
  w.write(path);
}

namespace {

// The inverse of axis_text: "x", "-y", ... or "X,Y,Z" (normalised).
Eigen::Vector3d parse_axis(const std::string& path, const std::string& text) {
  for (int i = 0; i < 3; ++i)
    for (double sign : {1.0, -1.0})
      if (text == std::string(sign < 0 ? "-" : "") + "xyz"[i]) return Eigen::Vector3d::Unit(i) * sign;
  Eigen::Vector3d a;
  std::stringstream in(text);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    if (n == 3 || !parse_finite(part, a[n])) n = 4;
    ++n;
  }
  if (n != 3 || !(a.norm() > 0)) throw file_error(path, "metadata 'bottle_axis' is not an axis: '" + text + "'");
  return a.normalized();
}

// "m1=... m2=... length=... height=... radius=..." (write_flipset's text).
BottleParams parse_bottle(const std::string& path, const std::string& text, double gravity) {
  BottleParams b;
  b.gravity = gravity;
  const std::pair<const char*, double*> fields[] = {
      {"m1", &b.m1}, {"m2", &b.m2}, {"length", &b.length}, {"height", &b.height}, {"radius", &b.radius}};
  std::stringstream in(text);
  std::string word;
  int seen = 0;
  while (in >> word) {
    const std::size_t eq = word.find('=');
    bool ok = false;
    for (const auto& [name, value] : fields)
      if (eq != std::string::npos && word.substr(0, eq) == name && parse_finite(word.substr(eq + 1), *value)) {
        ok = true;
        ++seen;
      }
    if (!ok) throw file_error(path, "metadata 'bottle' has a malformed entry '" + word + "'");
  }
  if (seen != 5) throw file_error(path, "metadata 'bottle' needs m1, m2, length, height and radius: '" + text + "'");
  try {
    b.validate();
  } catch (const Error& e) {
    throw file_error(path, std::string("metadata 'bottle': ") + e.what());
  }
  return b;
}

}  // namespace

FlipsetFile read_flipset(const std::string& path, const RobotModel& robot) {
  const int dof = robot.dof();
  const tkb::File f = tkb::File::open(path);
  if (f.kind() != tkb::kKindFlipset) throw file_error(path, "is a " + f.kind() + " file, need a FLIPSET file");
  require_made_for(f, robot);
  FlipsetFile out;
  out.bottle = parse_bottle(path, f.meta_required("bottle"), f.meta_double("gravity"));
  out.bottle_axis = parse_axis(path, f.meta_required("bottle_axis"));
  out.land_z = f.meta_double("land_z");
  out.land_pitch = f.meta_double("land_pitch");
  out.grip_height = f.meta_double("grip_height");
  const tkb::ArrayInfo& a = f.require("flips", tkb::DType::f64, 2);
  const auto col = [&](const std::string& name) -> long {
    const auto it = std::find(a.columns.begin(), a.columns.end(), name);
    if (it == a.columns.end()) throw file_error(path, "array 'flips' has no column '" + name + "'");
    return it - a.columns.begin();
  };
  std::vector<long> cq;
  for (int i = 1; i <= dof; ++i) cq.push_back(col("q" + std::to_string(i)));
  const long cx = col("land_x");
  const auto M = f.matrix<double>("flips");
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    Eigen::VectorXd q(dof);
    for (int i = 0; i < dof; ++i) q[i] = M(r, cq[static_cast<std::size_t>(i)]);
    if (!q.allFinite() || !std::isfinite(M(r, cx)))
      throw file_error(path, "row " + std::to_string(r) + " of 'flips' is not finite");
    out.q.push_back(q);
    out.land_x.push_back(M(r, cx));
  }
  return out;
}

}  // namespace throwkit
