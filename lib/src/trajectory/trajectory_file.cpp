// The TRAJECTORY .tkb writer and reader.
#include "throwkit/trajectory/trajectory_file.hpp"

#include <cmath>
#include <map>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/io/provenance.hpp"
#include "throwkit/io/sha256.hpp"
#include "throwkit/trajectory/trajectory_schema.hpp"

namespace throwkit::trajectory {

namespace {

const char* const kScalarCols[] = {"throw",         "t_release",     "t_end",          "t_gripper",
                                   "t_start_pad",   "approach",      "braking",        "approach_bound",
                                   "approach_joint_only", "scale_approach", "scale_brake", "slowest_joint",
                                   "release_push",  "release_push_time", "brake_proportional", "peak_v",     "peak_a",
                                   "peak_j",        "peak_w",        "peak_dw",        "peak_ddw",
                                   "target_x",      "target_y",      "target_z"};
constexpr int kScalars = sizeof(kScalarCols) / sizeof(kScalarCols[0]);
const std::vector<std::string> kPieceCols = {"throw", "joint", "t0", "dt", "q", "dq", "ddq", "jerk"};

}  // namespace

TrajectoryMeta trajectory_meta_for(const RobotModel& robot, const std::string& limits_path, const std::string& tool,
                                   const std::string& command) {
  TrajectoryMeta m;
  m.robot = robot.urdf_path();
  m.robot_sha256 = robot.urdf_sha256();
  m.limits = limits_path;
  m.limits_sha256 = sha256_file_hex(limits_path);
  m.base = robot.base_link();
  m.tip = robot.tip_link();
  m.tool = tool;
  m.command = command;
  return m;
}

std::vector<std::string> trajectory_throw_columns(int dof, bool without_ddq) {
  std::vector<std::string> c(kScalarCols, kScalarCols + kScalars);
  for (const char* g : {"start", "q", "dq", "ddq"})
    if (!(without_ddq && std::string(g) == "ddq"))
      for (int i = 1; i <= dof; ++i) c.push_back(g + std::to_string(i));
  return c;
}

tkb::SchemaWriter make_trajectory_writer(const std::vector<TrajectoryRecord>& records, const TrajectoryMeta& meta) {
  const int n = records.empty() ? 0 : records.front().tr.dof();
  const std::vector<std::string> cols = trajectory_throw_columns(n);
  std::vector<double> rows, pieces;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const TrajectoryRecord& r = records[k];
    const ThrowTrajectory& t = r.tr;
    if (t.dof() != n) throw internal_error("trajectory file: records with different joint counts");
    const double v[kScalars] = {static_cast<double>(r.row), t.t_release, t.t_end, t.t_gripper, t.t_start_pad,
                                t.approach(), t.braking(), t.approach_bound, t.approach_joint_only,
                                t.scale_approach, t.scale_brake, static_cast<double>(t.slowest_joint + 1),
                                t.release_push, t.release_push_time, t.brake_proportional ? 1.0 : 0.0, t.peaks.v, t.peaks.a, t.peaks.j,
                                t.peaks.w, t.peaks.dw, t.peaks.ddw, r.target.x(), r.target.y(), r.target.z()};
    // No file holds a number that is not finite (the target aside: NaN when there is none); a
    // computed one is a bug or an input that slipped through its checks, never a result.
    for (int j = 0; j < kScalars; ++j)
      if (!std::isfinite(v[j]) && !(j >= 21 && std::isnan(v[j])))
        throw internal_error(std::string("trajectory file: throw ") + std::to_string(k) + ": column '" +
                             kScalarCols[j] + "' is not finite (" + format_double(v[j]) + ")");
    const Eigen::VectorXd ddq = r.ddq_r.size() == n ? r.ddq_r : Eigen::VectorXd::Zero(n);
    for (const Eigen::VectorXd* x : {&r.start, &r.q_r, &r.dq_r, &ddq})
      if (!x->allFinite())
        throw internal_error("trajectory file: throw " + std::to_string(k) + ": a joint value is not finite");
    rows.insert(rows.end(), v, v + kScalars);
    for (const Eigen::VectorXd* x : {&r.start, &r.q_r, &r.dq_r, &ddq}) rows.insert(rows.end(), x->data(), x->data() + n);
    for (int i = 0; i < n; ++i)
      for (const Piece& p : t.joints[i])
        pieces.insert(pieces.end(), {static_cast<double>(k), static_cast<double>(i + 1), p.t0, p.dt, p.q,
                                     p.dq, p.ddq, p.jerk});
  }
  tkb::SchemaWriter w(trajectory_schema());
  tkb::Provenance p;
  p.tool = meta.tool;
  p.command = meta.command;
  p.robot = meta.robot;
  p.robot_sha256 = meta.robot_sha256;
  p.limits = meta.limits;
  p.limits_sha256 = meta.limits_sha256;
  p.base = meta.base;
  p.tip = meta.tip;
  tkb::add_provenance(w, p);
  w.set_meta("rate", meta.rate);
  w.set_meta("release_delay", meta.release_delay);
  w.set_meta("cartesian_limit", meta.cartesian);
  if (!meta.limit_scale.unit()) w.set_meta("limit_scale", meta.limit_scale.text());
  w.set_meta("dof", n);
  w.set_meta("count", static_cast<long>(records.size()));
  if (meta.scene) scene::write_scene_meta(w, *meta.scene);
  w.add_array("throws", rows.data(), {static_cast<int64_t>(records.size()), static_cast<int64_t>(cols.size())}, cols);
  w.add_array("pieces", pieces.data(), {static_cast<int64_t>(pieces.size() / 8), 8}, kPieceCols);
  return w;
}

TrajectoryFile read_trajectory_file(const std::string& path) {
  const tkb::File f = tkb::open(path, trajectory_schema());
  TrajectoryFile out;
  TrajectoryMeta& m = out.meta;
  m.robot = f.meta_required("robot");
  m.robot_sha256 = f.meta_required("robot_sha256");
  m.limits = f.meta_required("limits");
  m.limits_sha256 = f.meta_required("limits_sha256");
  m.tool = f.meta_required("tool");
  m.base = f.meta_required("base");
  m.tip = f.meta_required("tip");
  m.command = f.meta("command").value_or("");
  m.rate = f.meta_double("rate");
  m.release_delay = f.meta_double("release_delay");
  m.cartesian = f.meta_required("cartesian_limit") == "true";
  m.scene = scene::read_scene_meta(f);
  if (const auto s = f.meta("limit_scale")) m.limit_scale = limit_scale_of({{"limit_scale", *s}}, path);
  const double dof_d = f.meta_double("dof");
  if (!(dof_d >= 1 && dof_d <= 64) || dof_d != std::floor(dof_d))
    throw file_error(path, "metadata 'dof' must be a joint count, got " + f.meta_required("dof"));
  const int n = static_cast<int>(dof_d);
  const auto& ti = f.require("throws", tkb::DType::f64, 2);
  const std::vector<std::string> want = trajectory_throw_columns(n);
  const bool has_ddq = ti.columns == want;
  if (!has_ddq && ti.columns != trajectory_throw_columns(n, true))
    throw file_error(path, "array 'throws' does not have the " + std::to_string(want.size()) +
                               " columns of a " + std::to_string(n) + "-joint trajectory file");
  const auto& pi = f.require("pieces", tkb::DType::f64, 2);
  if (pi.columns != kPieceCols) throw file_error(path, "array 'pieces' does not have columns throw,joint,t0,dt,q,dq,ddq,jerk");
  if (!(std::isfinite(m.rate) && m.rate > 0))
    throw file_error(path, "metadata 'rate' must be a finite sample rate > 0 [Hz], got " + f.meta_required("rate"));
  if (!(std::isfinite(m.release_delay) && m.release_delay >= 0 && m.release_delay <= kMaxTrajectoryDuration))
    throw file_error(path, "metadata 'release_delay' must be in [0, " + format_double(kMaxTrajectoryDuration) +
                               "] [s], got " + f.meta_required("release_delay"));
  const auto T = f.matrix<double>("throws");
  const auto P = f.matrix<double>("pieces");
  out.records.resize(static_cast<std::size_t>(T.rows()));
  for (Eigen::Index k = 0; k < T.rows(); ++k) {
    TrajectoryRecord& r = out.records[static_cast<std::size_t>(k)];
    ThrowTrajectory& t = r.tr;
    const auto c = [&](int j) { return T(k, j); };
    const auto bad = [&](const std::string& what) {
      return file_error(path, "array 'throws' row " + std::to_string(k) + ": " + what);
    };
    // Every value a reader uses is finite (the target may be absent: all three NaN).
    for (Eigen::Index j = 0; j < T.cols(); ++j)
      if (!std::isfinite(T(k, j)) && !(j >= 21 && j <= 23 && std::isnan(T(k, j))))
        throw bad("column '" + want[static_cast<std::size_t>(j)] + "' is not a finite number, got " +
                  format_double(T(k, j)));
    if (std::isnan(c(21)) != std::isnan(c(22)) || std::isnan(c(21)) != std::isnan(c(23)))
      throw bad("target_x, target_y, target_z must be all finite or all NaN (no target)");
    if (!(c(0) >= 0 && c(0) <= 9.0e15 && c(0) == std::floor(c(0))))
      throw bad("column 'throw' must be a row number >= 0, got " + format_double(c(0)));
    if (!(c(11) >= 1 && c(11) <= n && c(11) == std::floor(c(11))))
      throw bad("column 'slowest_joint' must be a joint 1.." + std::to_string(n) + ", got " + format_double(c(11)));
    if (!(c(14) == 0 || c(14) == 1)) throw bad("column 'brake_proportional' must be 0 or 1, got " + format_double(c(14)));
    // The times: 0 <= t_start_pad <= t_release <= t_end <= kMaxTrajectoryDuration, the gripper
    // command release_delay before the release.
    const double t_pad = c(4), t_rel = c(1), t_end = c(2), t_grip = c(3);
    if (!(t_end >= 0 && t_end <= kMaxTrajectoryDuration))
      throw bad("t_end must be in [0, " + format_double(kMaxTrajectoryDuration) + "] [s], got " + format_double(t_end));
    if (!(0 <= t_pad && t_pad <= t_rel && t_rel <= t_end))
      throw bad("needs 0 <= t_start_pad <= t_release <= t_end [s], got " + format_double(t_pad) + ", " +
                format_double(t_rel) + ", " + format_double(t_end));
    if (!(std::abs(t_rel - t_grip - m.release_delay) <= 1e-9 * std::max(1.0, t_rel)))
      throw bad("t_gripper " + format_double(t_grip) + " s is not the release " + format_double(t_rel) +
                " s minus the file's release_delay " + format_double(m.release_delay) + " s");
    r.row = static_cast<long>(c(0));
    t.t_release = c(1);
    t.t_end = c(2);
    t.t_gripper = c(3);
    t.t_start_pad = c(4);
    t.approach_bound = c(7);
    t.approach_joint_only = c(8);
    t.scale_approach = c(9);
    t.scale_brake = c(10);
    t.slowest_joint = static_cast<int>(c(11)) - 1;
    t.release_push = c(12);
    t.release_push_time = c(13);
    t.brake_proportional = c(14) != 0;
    t.peaks.v = c(15);
    t.peaks.a = c(16);
    t.peaks.j = c(17);
    t.peaks.w = c(18);
    t.peaks.dw = c(19);
    t.peaks.ddw = c(20);
    r.target = {c(21), c(22), c(23)};
    r.start = T.row(k).segment(kScalars, n).transpose();
    r.q_r = T.row(k).segment(kScalars + n, n).transpose();
    r.dq_r = T.row(k).segment(kScalars + 2 * n, n).transpose();
    r.ddq_r = has_ddq ? Eigen::VectorXd(T.row(k).segment(kScalars + 3 * n, n).transpose()) : Eigen::VectorXd::Zero(n);
    t.joints.assign(n, {});
  }
  for (Eigen::Index p = 0; p < P.rows(); ++p) {
    const double k = P(p, 0), j = P(p, 1);
    if (!(k >= 0 && k < static_cast<double>(T.rows()) && k == std::floor(k) && j >= 1 && j <= n && j == std::floor(j)))
      throw file_error(path, "array 'pieces' row " + std::to_string(p) + " names no throw/joint of this file");
    const Piece pc{P(p, 2), P(p, 3), P(p, 4), P(p, 5), P(p, 6), P(p, 7)};
    for (const double x : {pc.t0, pc.dt, pc.q, pc.dq, pc.ddq, pc.jerk})
      if (!std::isfinite(x)) throw file_error(path, "array 'pieces' row " + std::to_string(p) + " is not finite");
    auto& ps = out.records[static_cast<std::size_t>(k)].tr.joints[static_cast<std::size_t>(j) - 1];
    if (pc.dt < 0 || (!ps.empty() && std::abs(ps.back().t0 + ps.back().dt - pc.t0) > 1e-9))
      throw file_error(path, "array 'pieces' row " + std::to_string(p) + " does not continue its joint's previous piece");
    ps.push_back(pc);
  }
  // Each joint's pieces run from t = 0 to at most t_end and pass through the recorded start and
  // release state.
  for (std::size_t k = 0; k < out.records.size(); ++k) {
    const TrajectoryRecord& r = out.records[k];
    const ThrowTrajectory& t = r.tr;
    const auto bad = [&](int i, const std::string& what) {
      return file_error(path, "throw " + std::to_string(k) + ", joint " + std::to_string(i + 1) + ": " + what);
    };
    for (int i = 0; i < n; ++i) {
      const std::vector<Piece>& ps = t.joints[static_cast<std::size_t>(i)];
      if (ps.empty()) throw file_error(path, "a throw has a joint without pieces");
      const double end = ps.back().t0 + ps.back().dt;
      if (ps.front().t0 != 0 || !(end <= t.t_end + 1e-9 * std::max(1.0, t.t_end)))
        throw bad(i, "its pieces span [" + format_double(ps.front().t0) + ", " + format_double(end) +
                         "] s, not from 0 to at most t_end " + format_double(t.t_end) + " s");
    }
    const ArmState s0 = t.at(0), sr = t.at(t.t_release);
    for (int i = 0; i < n; ++i) {
      const double tol = 1e-6;
      if (!(std::abs(s0.q[i] - r.start[i]) <= tol * std::max(1.0, std::abs(r.start[i])) && std::abs(s0.dq[i]) <= tol))
        throw bad(i, "its pieces do not start at rest at start" + std::to_string(i + 1) + " = " +
                         format_double(r.start[i]) + " rad");
      if (!(std::abs(sr.q[i] - r.q_r[i]) <= tol * std::max(1.0, std::abs(r.q_r[i])) &&
            std::abs(sr.dq[i] - r.dq_r[i]) <= tol * std::max(1.0, std::abs(r.dq_r[i]))))
        throw bad(i, "its pieces are at " + format_double(sr.q[i]) + " rad, " + format_double(sr.dq[i]) +
                         " rad/s at the release, not q" + std::to_string(i + 1) + ", dq" + std::to_string(i + 1) +
                         " = " + format_double(r.q_r[i]) + ", " + format_double(r.dq_r[i]));
    }
  }
  return out;
}

}  // namespace throwkit::trajectory
