#include "throwkit/trajectory/trajectory_schema.hpp"

#include "throwkit/io/provenance.hpp"
#include "throwkit/robot/limit_scale.hpp"
#include "throwkit/scene/scene_meta.hpp"
#include "throwkit/trajectory/trajectory_file.hpp"

namespace throwkit::trajectory {

namespace {

tkb::Schema make() {
  using tkb::MetaType;
  const std::vector<tkb::ArraySpec> arrays = {
      {"throws", tkb::DType::f64, 2, "[N, 24 + 4n]", {},
       "`throw, t_release, t_end, t_gripper, t_start_pad, approach, braking, approach_bound, approach_joint_only, "
       "scale_approach, scale_brake, slowest_joint, release_push, release_push_time, brake_proportional, peak_v, "
       "peak_a, peak_j, peak_w, peak_dw, peak_ddw, target_x, target_y, target_z, start1..n, q1..n, dq1..n, ddq1..n`",
       "", "one summary row per planned throw (times [s], peaks of the tip, start and release state with its "
       "joint accelerations [rad/s^2]; files without `ddq1..n` read as zero release acceleration)"},
      {"pieces", tkb::DType::f64, 2, "[P, 8]",
       {{"throw", "", "0-based row of `throws`"},
        {"joint", "", "1-based joint"},
        {"t0", "s", "start of the piece from the trajectory's start"},
        {"dt", "s", "duration, >= 0"},
        {"q", "rad", "position at t0"},
        {"dq", "rad/s", "velocity at t0"},
        {"ddq", "rad/s^2", "acceleration at t0"},
        {"jerk", "rad/s^3", "constant jerk of the piece"}},
       "", "", "constant-jerk pieces, back to back per joint from t0 = 0; a joint is at rest after its last"},
  };
  std::vector<tkb::KeySpec> keys = {
      {"rate", MetaType::real, "Hz", "sample rate the release instant is aligned to"},
      {"release_delay", MetaType::real, "s", "gripper open command lead before the release"},
      {"cartesian_limit", MetaType::boolean, "", "whether the Cartesian limits were enforced"},
      {"dof", MetaType::integer, "", "joints `n`"},
      {"count", MetaType::integer, "", "rows of `throws`"},
  };
  keys.push_back(limit_scale_key());
  for (const tkb::KeySpec& k : scene::scene_keys()) keys.push_back(k);
  return tkb::schema_with_provenance(kKindTrajectory, true, arrays, keys);
}

}  // namespace

const tkb::Schema& trajectory_schema() {
  static const tkb::Schema s = make();
  return s;
}

}  // namespace throwkit::trajectory
