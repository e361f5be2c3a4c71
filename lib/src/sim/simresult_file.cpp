#include "throwkit/sim/simresult_file.hpp"

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/sim/sim_rows.hpp"
#include "throwkit/sim/simresult_schema.hpp"

namespace throwkit::sim {

namespace {

template <class V>
std::string list(const V& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? "," : "") + format_double(v[i]);
  return s;
}

}  // namespace

tkb::SchemaWriter make_simresult_writer(const std::vector<TrialResult>& results, const std::vector<long>& rows,
                                        const SimresultMeta& m) {
  if (rows.size() != results.size()) throw internal_error("simresult file: one THROWSET row per result needed");
  const std::vector<std::string> cols = result_columns();
  std::vector<double> data;
  long in_box = 0, upright = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const std::vector<double> v = result_numbers(results[i], rows[i]);
    data.insert(data.end(), v.begin(), v.end());
    in_box += results[i].outcome.in_box ? 1 : 0;
    upright += results[i].outcome.upright ? 1 : 0;
  }
  tkb::SchemaWriter w(simresult_schema());
  tkb::add_provenance(w, m.provenance);
  const SceneSpec& s = m.scene;
  const bool ball = s.object.kind == ObjectKind::ball;
  const BatchOptions& b = m.batch;
  w.set_meta("trajectory", m.trajectory);
  w.set_meta("trajectory_sha256", m.trajectory_sha256);
  if (!m.flipset.empty()) {
    w.set_meta("flipset", m.flipset);
    w.set_meta("flipset_sha256", m.flipset_sha256);
  }
  w.set_meta("timestep", s.timestep);
  w.set_meta("box_size", list(s.box.size));
  w.set_meta("ground_z", s.ground_z);
  if (s.ground_z < 0 && ball) {
    w.set_meta("mount", scene::mount_kind_name(s.mount.kind));
    w.set_meta("mount_size", format_double(s.mount.size.x()) + "," + format_double(s.mount.size.y()));
    w.set_meta("obstacles", static_cast<long>(s.obstacles.size()));
  }
  if (!m.geoms.empty()) {
    std::string g;
    for (const std::string& name : m.geoms) g += (g.empty() ? "" : ",") + name;
    w.set_meta("geoms", g);
  }
  const BottleParams& bp = s.object.bottle;
  w.set_meta("object", ball ? std::string("ball")
                            : "bottle m1=" + format_double(bp.m1) + " m2=" + format_double(bp.m2) + " length=" +
                                  format_double(bp.length) + " height=" + format_double(bp.height) + " radius=" +
                                  format_double(bp.radius));
  w.set_meta("object_radius", s.object.hold_radius());
  w.set_meta("object_mass", ball ? s.object.mass : bp.mass());
  w.set_meta("upright_tol", s.object.upright_tol);
  w.set_meta("friction", list(s.contact.friction));
  w.set_meta("solref", list(s.contact.solref));
  w.set_meta("solimp", list(s.contact.solimp));
  w.set_meta("condim", static_cast<long>(s.contact.condim));
  w.set_meta("finger_speed", s.gripper.finger_speed);
  w.set_meta("gripper_delay", b.gripper_delay);
  w.set_meta("release_delay", b.release_delay);
  w.set_meta("speed_scale", b.speed_scale);
  w.set_meta("trials", static_cast<long>(b.trials));
  w.set_meta("release_jitter", b.release_jitter);
  w.set_meta("speed_noise", b.speed_noise);
  w.set_meta("seed", static_cast<long>(b.seed));
  w.set_meta("count", static_cast<long>(results.size()));
  w.set_meta("in_box", in_box);
  w.set_meta("upright", upright);
  w.add_array("results", data.data(), {static_cast<int64_t>(results.size()), static_cast<int64_t>(cols.size())}, cols);
  return w;
}

}  // namespace throwkit::sim
