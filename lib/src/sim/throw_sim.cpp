// The simulation loop of one throw (docs/sim.md).
#include "throwkit/sim/throw_sim.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "throwkit/core/error.hpp"

namespace throwkit::sim {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::Vector3d object_spin_world(const mjModel* m, const mjData* d, int qadr, int dadr) {
  (void)m;
  // a free joint's angular velocity is in the body's own frame
  const mjtNum* q = d->qpos + qadr + 3;
  const Eigen::Quaterniond rot(q[0], q[1], q[2], q[3]);
  const mjtNum* w = d->qvel + dadr + 3;
  return rot.normalized() * Eigen::Vector3d(w[0], w[1], w[2]);
}

}  // namespace

const char* first_hit_name(FirstHit h) {
  switch (h) {
    case FirstHit::box_floor: return "box_floor";
    case FirstHit::box_wall: return "box_wall";
    case FirstHit::ground: return "ground";
    case FirstHit::scenery: return "mount_or_obstacle";
    case FirstHit::none: break;
  }
  return "none";
}

ThrowSimulator::ThrowSimulator(const SimModel& model, const RobotModel& robot, StopRule stop)
    : model_(model), kin_(robot), stop_(stop) {
  d_ = mj_makeData(model_.model());
  if (!d_) throw internal_error("MuJoCo: cannot allocate the simulation data");
}

ThrowSimulator::~ThrowSimulator() { mj_deleteData(d_); }

void ThrowSimulator::attach() {
  const mjModel* m = model_.model();
  mj_kinematics(m, d_);
  mj_comPos(m, d_);
  mj_comVel(m, d_);
  const int s = model_.tcp_site_;
  mjtNum vel[6];  // angular then linear, in the site's frame
  mj_objectVelocity(m, d_, mjOBJ_SITE, s, vel, 1);
  mjtNum quat[4];
  mju_mat2Quat(quat, d_->site_xmat + 9 * s);
  mjtNum* q = d_->qpos + model_.object_qpos_;
  for (int a = 0; a < 3; ++a) q[a] = d_->site_xpos[3 * s + a];
  for (int a = 0; a < 4; ++a) q[3 + a] = quat[a];
  mjtNum lin[3];
  mju_mulMatVec(lin, d_->site_xmat + 9 * s, vel + 3, 3, 3);  // to the world frame
  mjtNum* v = d_->qvel + model_.object_dof_;
  for (int a = 0; a < 3; ++a) {
    v[a] = lin[a];
    v[3 + a] = vel[a];  // the ball's frame is the site's frame
  }
}

ThrowOutcome ThrowSimulator::run(const trajectory::ThrowTrajectory& tr, const Eigen::VectorXd& q_r,
                                 const Eigen::VectorXd& dq_r, const Eigen::Vector3d& target,
                                 const TrialSettings& trial, bool trace) {
  if (tr.dof() != model_.dof()) throw internal_error("throw simulation: trajectory and model joint counts differ");
  if (!(model_.target() - target).isZero(0)) model_.move_box(target);
  const mjModel* m = model_.model();
  const SceneSpec& spec = model_.spec();
  mj_resetData(m, d_);

  ThrowOutcome out;
  Eigen::Matrix3d R_plan;
  const double rate = trial.speed_scale;  // playback rate
  out.t_command = tr.t_gripper / rate + trial.command_shift;
  out.t_open = out.t_command + std::max(trial.gripper_delay, 0.0);
  out.t_release_plan = tr.t_release;  // the plan as in the file, whatever the playback rate
  {
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, tr.dof());
    out.p_plan = kin_.position(q_r);
    kin_.jacobian(q_r, J);
    out.v_plan = J.topRows<3>() * dq_r;
    out.w_plan = J.bottomRows<3>() * dq_r;
    R_plan = kin_.pose(q_r).linear();
    out.dir_plan_tcp = R_plan.transpose() * out.v_plan.normalized();
    out.finger_axis_z = R_plan(2, 1);
  }
  const Eigen::Vector3d g(0, 0, -spec.gravity);
  const double dt = m->opt.timestep;
  const double r_hold = spec.object.hold_radius();
  const bool bottle = spec.object.kind == ObjectKind::bottle;
  // a bottle: its top (the body's origin) to its centre of mass and to its base centre, body frame
  const Eigen::Vector3d to_com = spec.object.bottle.com_offset() * spec.object.bottle_axis;
  const Eigen::Vector3d to_base = spec.object.bottle.height * spec.object.bottle_axis;
  // the planned flight of what the trace follows: a bottle's centre of mass flies the parabola
  Eigen::Vector3d plan_p = out.p_plan, plan_v = out.v_plan;
  if (bottle) {
    plan_p += R_plan * to_com;
    plan_v += out.w_plan.cross(R_plan * to_com);
  }
  const double speed = spec.gripper.finger_speed, r_open = spec.gripper.max_opening;
  const double hx = spec.box.size.x() / 2, hy = spec.box.size.y() / 2, floor_z = target.z() - spec.box.size.z();
  const double t_arm_end = tr.t_end / rate;
  const double t_limit = std::max(t_arm_end, out.t_open) + stop_.max_time;
  const int n = tr.dof();
  const int qo = model_.object_qpos_, vo = model_.object_dof_;

  bool freed = false, released = false;  // the hold ended; the release contact ended
  double t_last_arm = 0;                  // last arm contact of the release
  double t_still = -1, t_ground = -1, t_trapped = -1;
  const auto trapped = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
    return std::abs(p.x() - target.x()) < hx && std::abs(p.y() - target.y()) < hy && p.z() > floor_z &&
           p.z() + v.squaredNorm() / (2 * spec.gravity) < target.z();
  };
  Eigen::Vector3d prev_pos = Eigen::Vector3d::Constant(kNaN);
  int slab_side[5] = {0, 0, 0, 0, 0};
  const auto object_pos = [&] { return Eigen::Vector3d(d_->qpos[qo], d_->qpos[qo + 1], d_->qpos[qo + 2]); };
  const auto object_vel = [&] { return Eigen::Vector3d(d_->qvel[vo], d_->qvel[vo + 1], d_->qvel[vo + 2]); };
  const auto object_rot = [&] {
    return Eigen::Quaterniond(d_->qpos[qo + 3], d_->qpos[qo + 4], d_->qpos[qo + 5], d_->qpos[qo + 6]).normalized();
  };
  // a point fixed in the object (body frame), its position and velocity
  const auto point_pos = [&](const Eigen::Vector3d& b) -> Eigen::Vector3d { return object_pos() + object_rot() * b; };
  const auto point_vel = [&](const Eigen::Vector3d& b) -> Eigen::Vector3d {
    return object_vel() + object_spin_world(m, d_, qo, vo).cross(object_rot() * b);
  };
  const auto mark_release = [&](double t) {
    out.t_release = t;
    out.p_release = object_pos();
    out.v_release = object_vel();
    out.w_release = object_spin_world(m, d_, qo, vo);
  };
  // the first contact of an arm geom with the scenery (mount, ground, box) among this step's contacts
  const auto note_arm_contact = [&](double t) {
    if (out.arm_contact) return;
    for (int c = 0; c < d_->ncon; ++c) {
      const mjContact& con = d_->contact[c];
      const GeomRole r1 = model_.geom_role_[static_cast<std::size_t>(con.geom1)];
      const GeomRole r2 = model_.geom_role_[static_cast<std::size_t>(con.geom2)];
      const auto armish = [](GeomRole r) { return r == GeomRole::arm || r == GeomRole::hand_probe; };
      const auto scenery = [](GeomRole r) {
        return r == GeomRole::ground || r == GeomRole::mount || r == GeomRole::obstacle || r == GeomRole::box_floor ||
               r == GeomRole::box_wall;
      };
      if ((armish(r1) && (scenery(r2) || armish(r2))) || (armish(r2) && scenery(r1))) {
        out.arm_contact = true;
        out.t_arm_contact = t;
        out.arm_contact_geom[0] = armish(r1) ? con.geom1 : con.geom2;
        out.arm_contact_geom[1] = armish(r1) ? con.geom2 : con.geom1;
        for (int e = 0; e < 2; ++e) {
          const char* name = mj_id2name(m, mjOBJ_GEOM, out.arm_contact_geom[e]);
          out.arm_contact_name[e] = name ? name : "geom" + std::to_string(out.arm_contact_geom[e]);
        }
        return;
      }
    }
  };
  // While held, the ball's state is the hand's and nothing else moves freely: without a trace the
  // run starts one step before the hold ends (the same outcome up to rounding: MuJoCo warm-starts
  // its solver from the previous step). The arm's own contacts with the scenery before that are
  // found by MuJoCo's collision detection at every step of the playback, without stepping.
  long k = trace ? 0 : std::max(0L, static_cast<long>(std::floor(out.t_open / dt)) - 1);
  const long k0 = k;
  for (long j = 0; j < k0; ++j) {
    const double t = static_cast<double>(j) * dt;
    const trajectory::ArmState st = tr.at(rate * t);
    for (int i = 0; i < n; ++i) d_->qpos[model_.arm_qpos_[static_cast<std::size_t>(i)]] = st.q[i];
    for (int f = 0; f < 2; ++f) d_->qpos[model_.finger_qpos_[f]] = r_hold;
    mj_kinematics(m, d_);
    mj_collision(m, d_);
    note_arm_contact(t);
    if (out.arm_contact) break;
  }
  mj_resetData(m, d_);
  for (;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const trajectory::ArmState st = tr.at(rate * t);
    for (int i = 0; i < n; ++i) {
      d_->qpos[model_.arm_qpos_[static_cast<std::size_t>(i)]] = st.q[i];
      d_->qvel[model_.arm_dof_[static_cast<std::size_t>(i)]] = rate * st.dq[i];
    }
    const double opening = std::min(r_hold + speed * std::max(t - out.t_open, 0.0), r_open);
    const double opening_speed = (t >= out.t_open && opening < r_open) ? speed : 0.0;
    for (int f = 0; f < 2; ++f) {
      d_->qpos[model_.finger_qpos_[f]] = opening;
      d_->qvel[model_.finger_dof_[f]] = opening_speed;
    }
    const bool held = t < out.t_open;
    if (held) {
      attach();
    } else if (!freed) {
      freed = true;
      attach();
      mark_release(t);
      out.t_open = t;
      t_last_arm = t;
    }
    if (trace) {
      TracePoint p;
      p.t = t;
      p.pos = bottle ? point_pos(to_com) : object_pos();
      p.vel = bottle ? point_vel(to_com) : object_vel();
      p.held = held;
      const double s = t - out.t_release_plan;
      p.planned = s >= 0 ? Eigen::Vector3d(plan_p + plan_v * s + 0.5 * g * s * s) : Eigen::Vector3d::Constant(kNaN);
      out.trace.push_back(p);
    }
    prev_pos = object_pos();
    mj_step(m, d_);
    const double tn = t + dt;
    note_arm_contact(t);
    if (!freed) continue;

    // contacts of this step (detected at t)
    bool arm_contact = false, ground_contact = false;
    for (int c = 0; c < d_->ncon; ++c) {
      const mjContact& con = d_->contact[c];
      const GeomRole r1 = model_.geom_role_[static_cast<std::size_t>(con.geom1)];
      const GeomRole r2 = model_.geom_role_[static_cast<std::size_t>(con.geom2)];
      if (r1 != GeomRole::object && r2 != GeomRole::object) continue;
      const GeomRole other = r1 == GeomRole::object ? r2 : r1;
      if (other == GeomRole::arm) {
        arm_contact = true;
      } else if (out.first_hit == FirstHit::none) {
        out.first_hit = other == GeomRole::box_floor  ? FirstHit::box_floor
                        : other == GeomRole::box_wall ? FirstHit::box_wall
                        : other == GeomRole::ground   ? FirstHit::ground
                                                      : FirstHit::scenery;
      }
      if (other == GeomRole::ground) ground_contact = true;
    }
    if (!released && !arm_contact && tn - t_last_arm > kReleaseGap) released = true;
    if (arm_contact && !released) {
      mark_release(tn);
      t_last_arm = tn;
    } else if (arm_contact && !out.hit_arm) {
      out.hit_arm = true;
      out.t_hit_arm = tn;
    }
    if (ground_contact && t_ground < 0) {
      t_ground = tn;
      if (bottle && tn > out.t_release) {  // where the bottle's base centre is when it touches down
        out.crossed = true;
        out.cross = point_pos(to_base).head<2>();
        out.land_error = (out.cross - target.head<2>()).norm();
      }
    }
    const Eigen::Vector3d pos = object_pos();
    // Breach: the centre, inside a box slab, crosses the slab's middle (MuJoCo then pushes it out
    // of the far side). slab_side[b]: which half of slab b the centre entered (0 = outside it).
    for (int b = 0; b < model_.box_count_; ++b) {
      const int gid = model_.box_geoms_[b];
      const mjtNum* c = d_->geom_xpos + 3 * gid;
      const mjtNum* half = m->geom_size + 3 * gid;
      int thin = 0;
      bool inside = true;
      for (int a = 0; a < 3; ++a) {
        inside = inside && std::abs(pos(a) - c[a]) < half[a];
        if (half[a] < half[thin]) thin = a;
      }
      const int now = pos(thin) >= c[thin] ? 1 : -1;
      if (!inside) {
        slab_side[b] = 0;
      } else if (slab_side[b] == 0) {
        slab_side[b] = now;
      } else if (slab_side[b] != now) {
        out.breach = true;
      }
    }
    if (!bottle && !out.crossed && prev_pos.z() >= target.z() && pos.z() < target.z() && tn > out.t_release) {
      const double a = (prev_pos.z() - target.z()) / (prev_pos.z() - pos.z());
      out.crossed = true;
      out.cross = (prev_pos + a * (pos - prev_pos)).head<2>();
      out.land_error = (out.cross - target.head<2>()).norm();
    }
    const Eigen::Vector3d vel = object_vel();
    // a bottle rests when its base stands still too (it could pivot about its top)
    if (vel.norm() < stop_.settle_speed && (!bottle || point_vel(to_base).norm() < stop_.settle_speed)) {
      if (t_still < 0) t_still = tn;
    } else {
      t_still = -1;
    }
    if (!bottle && trapped(pos, vel)) {
      if (t_trapped < 0) t_trapped = tn;
    } else {
      t_trapped = -1;
    }
    const bool arm_done = tn >= t_arm_end;
    const bool rested = t_still >= 0 && tn - t_still >= stop_.settle_time;
    const bool caught = t_trapped >= 0 && tn - t_trapped >= stop_.trapped_time;
    const bool grounded = !bottle && t_ground >= 0 && tn - t_ground >= stop_.after_ground;
    if ((arm_done && (rested || caught)) || grounded || tn >= t_limit) {
      out.settled = rested;
      out.in_box = t_trapped >= 0 && out.t_release < tn;
      out.t_end = tn;
      break;
    }
  }
  out.steps = k + 1 - k0;
  out.rest = object_pos();
  if (bottle) {
    const Eigen::Vector3d axis = object_rot() * spec.object.bottle_axis;
    out.tilt = std::acos(std::clamp(-axis.z(), -1.0, 1.0));
    out.upright = out.settled && out.tilt <= spec.object.upright_tol;
    out.rest = point_pos(to_base);
  }
  return out;
}

}  // namespace throwkit::sim
