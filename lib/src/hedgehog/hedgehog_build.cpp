#include "throwkit/hedgehog/hedgehog_build.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "throwkit/core/format.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/thread_pool.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/robot/radial_distance.hpp"
#include "throwkit/core/progress.hpp"
#include "throwkit/hedgehog/mesh_shard.hpp"
#include "throwkit/lp/speed_dual.hpp"
#include "throwkit/lp/velocity_lp.hpp"
#include "throwkit/robot/ready_pose.hpp"
#include "throwkit/robot/tip_motion.hpp"

namespace throwkit {

const char* lp_name(HedgehogLp lp) { return lp == HedgehogLp::pinv ? "pinv" : "full"; }

const char* sv_jacobian_name(SvJacobian j) { return j == SvJacobian::full ? "full" : "linear"; }

std::vector<int32_t> Hedgehog::config_index() const {
  std::vector<int32_t> out(slot_mesh.size(), -1);
  for (size_t s = 0; s < slot_mesh.size(); ++s) {
    if (slot_mesh[s] < 0) continue;
    auto it = std::lower_bound(config_mesh.begin(), config_mesh.end(), slot_mesh[s]);
    out[s] = static_cast<int32_t>(it - config_mesh.begin());
  }
  return out;
}

namespace {

constexpr int kMaxDof = RevoluteChain::kMaxDof;
constexpr int64_t kChunk = 1 << 16;  // mesh points per binning task
constexpr int kBlock = 512;          // candidates per direction sweep (cache-sized scratch)

//! (vmax descending, mesh index ascending): the order the K best are kept in.
inline bool better(double va, int64_t ia, double vb, int64_t ib) { return va > vb || (va == vb && ia < ib); }

//! Direction frame [u e1 e2] of (phi, gamma) in the configuration's radial frame.
struct DirFrame {
  double u[3], e1[3], e2[3];
};

//! Per-candidate data in the radial frame (tip azimuth rotated to 0).
struct Candidate {
  int64_t mesh = 0;
  double Jr[3 * kMaxDof];  // column-major 3 x n
  double W[3 * kMaxDof];   // row-major n x 3: J+ of Jr
  double m[kMaxDof];       // joint speed bounds at this configuration: |dq_i| <= m_i
  double invm[kMaxDof];    // 1 / m_i (inf where m_i = 0)
};

//! One worker's scratch and the logic for one position cell.
class CellWorker {
 public:
  CellWorker(const HedgehogSetup& setup, const HedgehogOptions& opt, const std::vector<DirFrame>& dirs)
      : setup_(setup), opt_(opt), dirs_(dirs), n_(setup.chain.dof()), K_(opt.keep), lp_(setup.chain.dof()) {
    Jv_.resize(3, n_);
    J_.resize(6, n_);
    cand_.resize(kBlock);
    ub_.resize(kBlock);
    sp_.resize(kBlock);
    std::vector<bool> meshed(static_cast<size_t>(n_), false);
    for (int j : setup.selection.meshed) meshed[static_cast<size_t>(j)] = true;
    for (int i = 0; i < n_; ++i) stop_[i] = opt.stoppable && meshed[static_cast<size_t>(i)];
  }

  HedgehogCounts counts;

  //! Processes the candidates of one cell and writes its slots into the output arrays.
  void run(const int64_t* mesh_idx, int64_t count, double* vmax, int64_t* slot_mesh, double* dq_max,
           Progress* progress) {
    const int64_t D = static_cast<int64_t>(dirs_.size());
    best_v_.assign(D * K_, -1.0);
    best_i_.assign(D * K_, -1);
    for (int64_t b0 = 0; b0 < count; b0 += kBlock) {
      int nb = 0;
      for (int64_t b = b0; b < std::min(count, b0 + kBlock); ++b)
        if (fill(mesh_idx[b], cand_[nb])) ++nb;
      counts.used += nb;
      counts.evaluated += static_cast<int64_t>(nb) * D;
      for (int64_t d = 0; d < D; ++d) sweep(d, nb);
      if (progress) progress->add(static_cast<uint64_t>(std::min<int64_t>(kBlock, count - b0)));
    }
    finalize(vmax, slot_mesh, dq_max);
  }

 private:
  //! FK + Jacobian + singular-value filter + radial frame; false when filtered out.
  bool fill(int64_t mesh, Candidate& c) {
    double q[kMaxDof];
    setup_.mesh.config(mesh, q);
    Eigen::Vector3d p;
    if (opt_.sv_jacobian == SvJacobian::full) {
      setup_.chain.jacobian(q, p, J_);
      Jv_ = J_.topRows<3>();
      // sigma_min(J) >= sv_min  <=>  J J^T - sv_min^2 I is positive definite (one 6x6 Cholesky).
      const Eigen::Matrix<double, 6, 6> G = J_ * J_.transpose();
      const double s2 = opt_.sv_min * opt_.sv_min;
      if (Eigen::LLT<Eigen::Matrix<double, 6, 6>>(G - s2 * Eigen::Matrix<double, 6, 6>::Identity()).info() !=
          Eigen::Success)
        return false;
    } else {
      setup_.chain.linear_jacobian(q, p, Jv_);
      const Eigen::Matrix3d G = Jv_ * Jv_.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
      es.computeDirect(G, Eigen::EigenvaluesOnly);
      if (std::sqrt(std::max(es.eigenvalues()(0), 0.0)) < opt_.sv_min) return false;
    }
    // the configuration itself must stand clear of the mount and of itself
    if (setup_.scene_check && !setup_.scene_check->check_pose(q, setup_.scene_boxes).ok) return false;
    const double a = std::atan2(p.y() - setup_.axis_point.y(), p.x() - setup_.axis_point.x());
    const double ca = std::cos(a), sa = std::sin(a);
    Eigen::Map<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jr(c.Jr, 3, n_);
    Jr.row(0) = ca * Jv_.row(0) + sa * Jv_.row(1);  // Rz(-a) Jv
    Jr.row(1) = -sa * Jv_.row(0) + ca * Jv_.row(1);
    Jr.row(2) = Jv_.row(2);
    const Eigen::Matrix3d Ginv = (Jr * Jr.transpose()).inverse();
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> W(c.W, n_, 3);
    W = Jr.transpose() * Ginv;
    for (int i = 0; i < n_; ++i) {
      double m = setup_.dq_limit(i);
      if (stop_[i]) {
        // the room to brake before the nearer limit (and to reach the speed from rest before it)
        const double room = std::max(std::min(q[i] - setup_.q_min(i), setup_.q_max(i) - q[i]), 0.0);
        m = std::min(m, std::sqrt(2 * setup_.ddq_limit(i) * room));
      }
      c.m[i] = m;
      c.invm[i] = m > 0 ? 1.0 / m : std::numeric_limits<double>::infinity();
    }
    c.mesh = mesh;
    return true;
  }

  //! Upper bound sum m|Jr^T u| and pinv speed of candidate c along direction d.
  void bounds(const Candidate& c, const DirFrame& f, double* ub, double* sp) const {
    double sum = 0, worst = 0;
    for (int i = 0; i < n_; ++i) {
      const double* J = c.Jr + 3 * i;
      const double* W = c.W + 3 * i;
      sum += c.m[i] * std::abs(J[0] * f.u[0] + J[1] * f.u[1] + J[2] * f.u[2]);
      const double w = std::abs(W[0] * f.u[0] + W[1] * f.u[1] + W[2] * f.u[2]);
      if (w > 0) worst = std::max(worst, w * c.invm[i]);
    }
    *ub = sum;
    *sp = worst > 0 ? 1.0 / worst : std::numeric_limits<double>::infinity();
  }

  //! Rows c, ax, ay of [u e1 e2]^T Jr.
  void project(const Candidate& c, const DirFrame& f, double* cc, double* ax, double* ay) const {
    for (int i = 0; i < n_; ++i) {
      const double* J = c.Jr + 3 * i;
      cc[i] = J[0] * f.u[0] + J[1] * f.u[1] + J[2] * f.u[2];
      ax[i] = J[0] * f.e1[0] + J[1] * f.e1[1] + J[2] * f.e1[2];
      ay[i] = J[0] * f.e2[0] + J[1] * f.e2[1] + J[2] * f.e2[2];
    }
  }

  void insert(int64_t d, double v, int64_t mesh) {
    double* bv = &best_v_[d * K_];
    int64_t* bi = &best_i_[d * K_];
    int pos = K_;
    while (pos > 0 && (bi[pos - 1] < 0 || better(v, mesh, bv[pos - 1], bi[pos - 1]))) --pos;
    if (pos >= K_) return;
    for (int k = K_ - 1; k > pos; --k) {
      bv[k] = bv[k - 1];
      bi[k] = bi[k - 1];
    }
    bv[pos] = v;
    bi[pos] = mesh;
  }

  //! Updates direction d's K best with the nb candidates of the current block.
  void sweep(int64_t d, int nb) {
    const DirFrame& f = dirs_[d];
    const double cap = setup_.cap;
    if (opt_.lp == HedgehogLp::pinv) {
      for (int b = 0; b < nb; ++b) {
        double ub, sp;
        bounds(cand_[b], f, &ub, &sp);
        insert(d, accel_capped(cand_[b], f, std::min(cap, sp)), cand_[b].mesh);
      }
      return;
    }
    // Full LP, branch and bound. v = min(cap, ub, max(sp, dual)) lies in [lb, ubc] with
    // lb = min(cap, ub, sp) and ubc = min(cap, ub); a candidate whose ubc cannot beat the K-th
    // best (or, for K = 1, the block's best lb) is skipped. Exact: every kept value is the same
    // pure function of (config, direction), so results do not depend on the visiting order.
    int first = 0;
    double T = -1;
    for (int b = 0; b < nb; ++b) {
      bounds(cand_[b], f, &ub_[b], &sp_[b]);
      const double lb = std::min(cap, std::min(ub_[b], sp_[b]));
      if (lb > T) {
        T = lb;
        first = b;
      }
    }
    // the block's best lb only bounds the single best, and not once the acceleration cap applies
    if (K_ > 1 || opt_.accel_cap) T = -1;
    double* bv = &best_v_[d * K_];
    int64_t* bi = &best_i_[d * K_];
    for (int step = 0; step < nb; ++step) {
      const int b = step == 0 ? first : (step <= first ? step - 1 : step);
      const Candidate& c = cand_[b];
      const double ubc = std::min(cap, ub_[b]);
      if (ubc < T) continue;
      const bool full = bi[K_ - 1] >= 0;
      if (full && !better(ubc, c.mesh, bv[K_ - 1], bi[K_ - 1])) continue;
      double v;
      if (std::min(ub_[b], sp_[b]) >= cap) {
        v = cap;  // pinv already reaches the cap, and full >= pinv
      } else {
        double cc[kMaxDof], ax[kMaxDof], ay[kMaxDof];
        project(c, f, cc, ax, ay);
        ++counts.solves;
        const SpeedDual sd = full_speed_dual(cc, ax, ay, c.m, n_, full ? bv[K_ - 1] : -1);
        if (sd.stopped) continue;  // an upper bound is already below the K-th best
        double s = sd.s;
        if (s < 0) s = general_lp(c, f, nullptr);
        v = std::min(cap, std::min(ub_[b], std::max(sp_[b], s)));
      }
      insert(d, accel_capped(c, f, v), c.mesh);
    }
  }

  //! The general simplex on the same LP (rotation-invariant, so in the radial frame).
  double general_lp(const Candidate& c, const DirFrame& f, double* dq) {
    Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic>> Jr(c.Jr, 3, n_);
    const Eigen::Vector3d u(f.u[0], f.u[1], f.u[2]);
    Eigen::Map<const Eigen::VectorXd> m(c.m, n_);
    Eigen::VectorXd out(n_);
    lp_.reset();
    const double s = lp_.solve(Jr, u, -m, m, std::numeric_limits<double>::infinity(), &out);
    ++counts.fallback;
    if (dq) for (int i = 0; i < n_; ++i) dq[i] = out(i);
    return s;
  }

  //! Joint velocity reaching v along direction d at candidate c.
  void velocity(const Candidate& c, const DirFrame& f, double v, double* dq) {
    double ub, sp;
    bounds(c, f, &ub, &sp);
    double s;  // speed reached by dq before scaling
    if (opt_.lp == HedgehogLp::pinv) {
      for (int i = 0; i < n_; ++i) {
        const double* W = c.W + 3 * i;
        dq[i] = W[0] * f.u[0] + W[1] * f.u[1] + W[2] * f.u[2];
      }
      s = 1;
    } else {
      double cc[kMaxDof], ax[kMaxDof], ay[kMaxDof];
      project(c, f, cc, ax, ay);
      const SpeedDual sd = full_speed_dual(cc, ax, ay, c.m, n_);
      if (sd.s >= 0 && full_speed_primal(sd, cc, ax, ay, c.m, n_, dq)) {
        s = 0;
        for (int i = 0; i < n_; ++i) s += cc[i] * dq[i];
      } else {
        s = general_lp(c, f, dq);
      }
    }
    const double scale = s > 0 ? v / s : 0;
    for (int i = 0; i < n_; ++i) dq[i] *= scale;
  }

  //! With HedgehogOptions::accel_cap: speed v of candidate c along f lowered until the tip's own
  //! acceleration J̇(q) q̇ (which grows with the speed squared) is within the Cartesian limits.
  //! The kept values are these, so sharded and whole builds rank the same.
  double accel_capped(const Candidate& c, const DirFrame& f, double v) {
    if (!opt_.accel_cap || !(v > 0)) return v;
    double q[kMaxDof], dq[kMaxDof];
    const double zero[kMaxDof] = {};
    setup_.mesh.config(c.mesh, q);
    velocity(c, f, v, dq);
    const TipMotion m = tip_.twist_rate(q, dq, zero);
    double s2 = 1;
    if (m.a.norm() > setup_.cart_accel) s2 = std::min(s2, setup_.cart_accel / m.a.norm());
    if (m.dw.norm() > setup_.rot_accel) s2 = std::min(s2, setup_.rot_accel / m.dw.norm());
    return s2 < 1 ? v * std::sqrt(s2) : v;
  }

  void finalize(double* vmax, int64_t* slot_mesh, double* dq_max) {
    const int64_t D = static_cast<int64_t>(dirs_.size());
    Candidate c;
    c.mesh = -1;
    for (int64_t d = 0; d < D; ++d) {
      for (int k = 0; k < K_; ++k) {
        const int64_t slot = d * K_ + k;
        const int64_t mesh = best_i_[slot];
        slot_mesh[slot] = mesh;
        double* dq = dq_max + slot * n_;
        if (mesh < 0) {
          vmax[slot] = 0;
          std::fill(dq, dq + n_, 0.0);
          continue;
        }
        vmax[slot] = best_v_[slot];
        if (c.mesh != mesh && !fill(mesh, c))
          throw internal_error("hedgehog: a kept configuration fails the filter on refill");
        velocity(c, dirs_[d], best_v_[slot], dq);
      }
    }
  }

  const HedgehogSetup& setup_;
  const HedgehogOptions& opt_;
  const std::vector<DirFrame>& dirs_;
  const int n_, K_;
  bool stop_[kMaxDof];  // joint i's bound is the stoppable one
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jv_;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J_;
  std::vector<Candidate> cand_;
  std::vector<double> ub_, sp_;
  std::vector<double> best_v_;
  std::vector<int64_t> best_i_;
  FullSpeedLp lp_;
  TipMotionModel tip_{setup_.chain};
};



}  // namespace

HedgehogSetup prepare_hedgehog(const RobotModel& robot, const LimitsProfile& profile, const HedgehogOptions& opt) {
  HedgehogSetup s = prepare_hedgehog(robot, profile.cart_speed_max, opt, profile.ddq_max);
  s.cart_accel = profile.cart_accel_max;
  s.rot_accel = profile.cart_rot_accel_max;
  return s;
}

HedgehogSetup prepare_hedgehog(const RobotModel& robot, double cart_speed_max, const HedgehogOptions& opt) {
  return prepare_hedgehog(robot, cart_speed_max, opt, Eigen::VectorXd());
}

HedgehogSetup prepare_hedgehog(const RobotModel& robot, double cart_speed_max, const HedgehogOptions& opt,
                               const Eigen::VectorXd& ddq_max) {
  const HedgehogGrid& g = opt.grid;
  for (const GridAxis* a : {&g.z, &g.phi, &g.gamma})
    if (a->count < 1) throw ValueError("hedgehog_grid", "empty hedgehog grid");
  if (g.kind == HedgehogKind::fixed && g.d.count < 1) throw ValueError("hedgehog_grid", "empty hedgehog grid");
  if (opt.bin == Binning::tolerance && !(opt.tol > 0)) throw ValueError("tol", "binning tolerance must be > 0 [m], got " + format_double(opt.tol));
  if (opt.keep < 1) throw ValueError("keep", "configurations kept per cell must be >= 1, got " + std::to_string(opt.keep));
  if (opt.shards < 1 || opt.shard < 1 || opt.shard > opt.shards)
    throw ValueError("shard", "shard " + std::to_string(opt.shard) + "/" + std::to_string(opt.shards) +
                                  " is out of range (need 1 <= K <= N)");
  if (!(opt.sv_min >= 0)) throw ValueError("sv_min", "smallest singular value sv_min must be >= 0, got " + format_double(opt.sv_min));

  if (g.position_cells() >= (int64_t(1) << 32)) throw ValueError("hedgehog_grid", "the hedgehog grid has too many (d, z) cells");
  HedgehogSetup s;
  s.ddq_limit = ddq_max;
  s.chain = RevoluteChain::from_kdl(robot.chain());
  s.joint_names = robot.joint_names();
  const JointLimits& lim = robot.limits();
  if (s.chain.dof() != robot.dof()) throw internal_error("chain conversion lost joints");
  if (s.chain.dof() > kMaxDof) throw input_error(robot.urdf_path() + ": more than 32 joints");
  s.dq_limit = lim.dq_max;
  s.q_min = lim.q_min;
  s.q_max = lim.q_max;
  if (opt.stoppable && s.ddq_limit.size() != s.chain.dof())
    throw input_error("stoppable release speeds need the limits profile's joint_acceleration_max (one per joint)");
  for (int i = 0; i < s.chain.dof(); ++i)
    if (!(lim.dq_max(i) > 0)) throw input_error(robot.urdf_path() + ": joint '" + s.joint_names[i] + "' has no velocity range");
  s.cap = opt.cartesian_limit ? cart_speed_max : std::numeric_limits<double>::infinity();
  if (!(s.cap > 0)) throw input_error("Cartesian speed limit must be > 0, got " + format_double(s.cap));

  const bool vertical = first_joint_vertical(s.chain);
  if (g.kind == HedgehogKind::fixed && !vertical)
    throw input_error(robot.urdf_path() + ": the first joint's axis is not vertical; the fixed-base hedgehog "
                      "needs it (report §2.2)");
  if (vertical) s.axis_point = s.chain.links()[0].t;

  if (opt.mesh_joints.empty()) {
    s.selection = select_mesh_joints(s.chain, lim.q_min, lim.q_max, s.joint_names);
  } else {
    s.selection.q_hold = Eigen::VectorXd::Zero(s.chain.dof());
    std::vector<int> js = opt.mesh_joints;
    std::sort(js.begin(), js.end());
    js.erase(std::unique(js.begin(), js.end()), js.end());
    for (int i : js)
      if (i < 0 || i >= s.chain.dof())
        throw ValueError("mesh_joints", "meshed joint " + std::to_string(i + 1) + " is not in the chain (1.." +
                                            std::to_string(s.chain.dof()) + ")");
    s.selection.meshed = js;
    for (int i = 0; i < s.chain.dof(); ++i) {
      if (std::find(js.begin(), js.end(), i) != js.end()) continue;
      s.selection.q_hold(i) = std::min(std::max(0.0, lim.q_min(i)), lim.q_max(i));
      s.selection.notes.push_back(s.joint_names[i] + " held at " + format_double(s.selection.q_hold(i)) + " (--mesh-joints)");
    }
  }
  s.mesh = JointMesh::make(s.selection, lim.q_min, lim.q_max, opt.dq, opt.joint_margin, s.joint_names);
  if (opt.scene) {
    // configurations at rest: no acceleration bound enters
    s.scene_check = std::make_shared<const scene::ClearanceChecker>(scene::ClearanceChecker::for_arm(
        robot, scene::kDefaultLinkRadius, 0, opt.arm_shapes, ready_pose(robot), opt.clearance,
        Eigen::VectorXd::Zero(robot.dof())));
    // the block at any turn of joint 1 lies in the square of its diagonal; it reaches far down
    scene::Scene world;
    world.mount = opt.mount;
    world.mount.size = Eigen::Vector2d::Constant(opt.mount.size.norm());
    for (const scene::Aabb& b : scene::mount_and_ground(world, -100))
      if (b.name != "ground") s.scene_boxes.push_back(b);
  }
  const int64_t size = s.mesh.size();
  if (size >= (int64_t(1) << 40))  // 16 B of binning pairs per configuration (below): over 16 TiB
    throw ValueError("dq", "joint mesh step dq " + format_double(opt.dq) +
                               " rad: the joint mesh has more than 2^40 (1.1e12) configurations; binning them alone "
                               "needs more than 16 TiB of memory (use a coarser --dq)");
  s.shard_runs = mesh_shard_runs(s.mesh, opt.shard, opt.shards);
  s.shard_size = mesh_runs_size(s.shard_runs);

  // Memory: binning pairs (8 B per pair while binning, 8 B in the sorted list), the output slots
  // (vmax, mesh index, dq_max; copied once more into the file image) and worker scratch.
  auto hits = [&](const GridAxis& a) -> uint64_t {
    if (opt.bin == Binning::nearest || a.count == 1 || a.step <= 0) return 1;
    return std::min<uint64_t>(a.count, static_cast<uint64_t>(std::floor(2 * opt.tol / a.step)) + 1);
  };
  const uint64_t mult = hits(g.z) * (g.kind == HedgehogKind::fixed ? hits(g.d) : 1);
  const uint64_t pairs = static_cast<uint64_t>(s.shard_size) * mult;
  const uint64_t slots = static_cast<uint64_t>(g.position_cells() * g.directions() * opt.keep);
  const uint64_t per_slot = 8 + 8 + 4 + 8 * static_cast<uint64_t>(s.chain.dof());
  const uint64_t threads = static_cast<uint64_t>(thread_count(opt.threads));
  s.memory_estimate = pairs * 16 + slots * per_slot * 3 + threads * (kBlock * sizeof(Candidate) + slots / std::max<uint64_t>(1, g.position_cells()) * 16) +
                      (uint64_t(16) << 20);
  return s;
}

CellCandidates bin_mesh(const HedgehogSetup& setup, const HedgehogOptions& opt, Progress* progress) {
  const HedgehogGrid& g = opt.grid;
  const int threads = thread_count(opt.threads);
  const int64_t cells = g.position_cells();
  // Phase 1: position-only FK over the shard's runs, binned into (d, z) cells. A chunk is
  // kChunk consecutive configurations of the shard (possibly several runs).
  const MeshRuns& runs = setup.shard_runs;
  std::vector<int64_t> run_pos(runs.size() + 1, 0);  // shard position of each run's start
  for (size_t r = 0; r < runs.size(); ++r) run_pos[r + 1] = run_pos[r] + (runs[r].second - runs[r].first);
  const int64_t shard_mesh = run_pos.back();
  // Calls f(begin, end, position of begin in the chunk) for the pieces of chunk ci, run by run.
  auto for_chunk_pieces = [&](int64_t ci, auto&& f) {
    const int64_t pb = ci * kChunk, pe = std::min(shard_mesh, pb + kChunk);
    size_t r = static_cast<size_t>(std::upper_bound(run_pos.begin(), run_pos.end(), pb) - run_pos.begin()) - 1;
    for (int64_t p = pb; p < pe; ++r) {
      const int64_t q = std::min(pe, run_pos[r + 1]);
      f(runs[r].first + (p - run_pos[r]), runs[r].first + (q - run_pos[r]), p - pb);
      p = q;
    }
  };
  const int64_t nchunks = (shard_mesh + kChunk - 1) / kChunk;
  std::vector<std::vector<uint64_t>> chunk_pairs(nchunks);  // (cell << 32) | position in chunk
  const MeshPositions walker(setup.chain, setup.mesh);
  if (progress) progress->start("binning", static_cast<uint64_t>(shard_mesh));
  parallel_for(nchunks, threads, [&](int64_t ci, int) {
    std::vector<uint64_t>& pairs = chunk_pairs[ci];
    int64_t npoints = 0;
    for_chunk_pieces(ci, [&](int64_t b, int64_t e, int64_t pos0) {
      npoints += e - b;
      walker.for_range(b, e, [&](int64_t index, const Eigen::Vector3d& p) {
        const auto zr = bin_axis(g.z, p.z(), opt.bin, opt.tol);
        if (zr.first > zr.second) return;
        std::pair<int64_t, int64_t> dr{0, 0};
        if (g.kind == HedgehogKind::fixed) {
          dr = bin_axis(g.d, radial_distance(p, setup.axis_point), opt.bin, opt.tol);
          if (dr.first > dr.second) return;
        }
        const uint64_t pos = static_cast<uint64_t>(pos0 + (index - b));
        for (int64_t id = dr.first; id <= dr.second; ++id)
          for (int64_t iz = zr.first; iz <= zr.second; ++iz) pairs.push_back((static_cast<uint64_t>(g.cell(id, iz)) << 32) | pos);
      });
    });
    if (progress) progress->add(static_cast<uint64_t>(npoints));
  });

  // Counting sort by cell; chunks in order keep mesh indices ascending within a cell (the runs
  // are ascending).
  CellCandidates out;
  std::vector<int64_t>& offset = out.offset;
  offset.assign(cells + 1, 0);
  for (const auto& v : chunk_pairs)
    for (uint64_t pr : v) ++offset[(pr >> 32) + 1];
  for (int64_t c = 0; c < cells; ++c) offset[c + 1] += offset[c];
  std::vector<int64_t>& cand = out.mesh;
  cand.resize(static_cast<size_t>(offset[cells]));
  {
    std::vector<int64_t> fillpos(offset.begin(), offset.end() - 1);
    std::vector<std::pair<int64_t, int64_t>> pieces;  // (position in chunk, mesh index) of each piece
    for (int64_t ci = 0; ci < nchunks; ++ci) {
      pieces.clear();
      for_chunk_pieces(ci, [&](int64_t b, int64_t, int64_t pos0) { pieces.push_back({pos0, b}); });
      size_t k = 0;  // pairs come in position order: the piece pointer only moves forward
      for (uint64_t pr : chunk_pairs[ci]) {
        const int64_t pos = static_cast<int64_t>(pr & 0xffffffffu);
        while (k + 1 < pieces.size() && pieces[k + 1].first <= pos) ++k;
        cand[fillpos[pr >> 32]++] = pieces[k].second + (pos - pieces[k].first);
      }
      std::vector<uint64_t>().swap(chunk_pairs[ci]);
    }
  }

  return out;
}

Hedgehog build_hedgehog(const HedgehogSetup& setup, const HedgehogOptions& opt, Progress* progress) {
  const HedgehogGrid& g = opt.grid;
  const int threads = thread_count(opt.threads);
  const int n = setup.chain.dof();
  const int64_t cells = g.position_cells();

  Hedgehog h;
  h.grid = g;
  h.keep = opt.keep;
  h.dof = n;
  h.counts.mesh = setup.mesh.size();
  h.counts.shard_mesh = setup.shard_size;

  const CellCandidates cc = bin_mesh(setup, opt, progress);
  const std::vector<int64_t>& offset = cc.offset;
  const std::vector<int64_t>& cand = cc.mesh;
  h.counts.binned = offset[cells];

  // Direction frames [u e1 e2] in the radial frame, (phi, gamma) in C order.
  std::vector<DirFrame> dirs;
  for (int64_t ip = 0; ip < g.phi.count; ++ip) {
    for (int64_t ig = 0; ig < g.gamma.count; ++ig) {
      const double ph = g.phi.value(ip), ga = g.gamma.value(ig);
      const double cp = std::cos(ph), sp = std::sin(ph), cg = std::cos(ga), sg = std::sin(ga);
      dirs.push_back(DirFrame{{cg * cp, cg * sp, sg}, {-sp, cp, 0}, {-sg * cp, -sg * sp, cg}});
    }
  }
  const int64_t D = static_cast<int64_t>(dirs.size());

  // Phase 2: every cell's directions; biggest cells first for load balance.
  const int64_t slots_per_cell = D * opt.keep;
  h.vmax.assign(cells * slots_per_cell, 0.0);
  h.slot_mesh.assign(cells * slots_per_cell, -1);
  h.dq_max.assign(cells * slots_per_cell * n, 0.0);
  std::vector<int64_t> order(cells);
  for (int64_t c = 0; c < cells; ++c) order[c] = c;
  std::stable_sort(order.begin(), order.end(), [&](int64_t a, int64_t b) {
    return offset[a + 1] - offset[a] > offset[b + 1] - offset[b];
  });
  if (progress) progress->start("directions", static_cast<uint64_t>(h.counts.binned));
  std::vector<std::unique_ptr<CellWorker>> workers(threads);
  for (auto& w : workers) w = std::make_unique<CellWorker>(setup, opt, dirs);
  parallel_for(cells, threads, [&](int64_t i, int tid) {
    const int64_t c = order[i];
    const int64_t count = offset[c + 1] - offset[c];
    if (count == 0) return;
    workers[tid]->run(cand.data() + offset[c], count, h.vmax.data() + c * slots_per_cell,
                      h.slot_mesh.data() + c * slots_per_cell, h.dq_max.data() + c * slots_per_cell * n, progress);
  });
  for (auto& w : workers) {
    h.counts.used += w->counts.used;
    h.counts.evaluated += w->counts.evaluated;
    h.counts.solves += w->counts.solves;
    h.counts.fallback += w->counts.fallback;
  }
  if (progress) progress->finish();

  // Distinct configurations in mesh order, with their tip positions.
  h.config_mesh = h.slot_mesh;
  std::sort(h.config_mesh.begin(), h.config_mesh.end());
  h.config_mesh.erase(std::unique(h.config_mesh.begin(), h.config_mesh.end()), h.config_mesh.end());
  if (!h.config_mesh.empty() && h.config_mesh.front() < 0) h.config_mesh.erase(h.config_mesh.begin());
  h.configs.resize(h.config_mesh.size() * n);
  h.tip_pos.resize(h.config_mesh.size() * 3);
  for (size_t r = 0; r < h.config_mesh.size(); ++r) {
    setup.mesh.config(h.config_mesh[r], &h.configs[r * n]);
    const Eigen::Vector3d p = setup.chain.position(&h.configs[r * n]);
    for (int k = 0; k < 3; ++k) h.tip_pos[r * 3 + k] = p(k);
  }
  return h;
}

Hedgehog merge_hedgehogs(const std::vector<Hedgehog>& parts) {
  if (parts.empty()) throw internal_error("merge_hedgehogs: nothing to merge");
  const Hedgehog& a = parts.front();
  for (const Hedgehog& p : parts)
    if (!(p.grid == a.grid) || p.keep != a.keep || p.dof != a.dof || p.slots() != a.slots())
      throw internal_error("merge_hedgehogs: parts of different builds");
  Hedgehog h;
  h.grid = a.grid;
  h.keep = a.keep;
  h.dof = a.dof;
  const int n = a.dof, K = a.keep;
  const int64_t groups = a.slots() / K;
  h.vmax.assign(a.slots(), 0.0);
  h.slot_mesh.assign(a.slots(), -1);
  h.dq_max.assign(a.slots() * n, 0.0);
  struct Entry {
    double v;
    int64_t mesh;
    const double* dq;
  };
  std::vector<Entry> all;
  for (int64_t gidx = 0; gidx < groups; ++gidx) {
    all.clear();
    for (const Hedgehog& p : parts)
      for (int k = 0; k < K; ++k) {
        const int64_t s = gidx * K + k;
        if (p.slot_mesh[s] >= 0) all.push_back({p.vmax[s], p.slot_mesh[s], &p.dq_max[s * n]});
      }
    std::sort(all.begin(), all.end(), [](const Entry& x, const Entry& y) { return better(x.v, x.mesh, y.v, y.mesh); });
    for (int k = 0; k < K && k < static_cast<int>(all.size()); ++k) {
      const int64_t s = gidx * K + k;
      h.vmax[s] = all[k].v;
      h.slot_mesh[s] = all[k].mesh;
      std::copy(all[k].dq, all[k].dq + n, &h.dq_max[s * n]);
    }
  }
  // Configurations: union of the parts' (disjoint mesh ranges), keeping only those still used.
  std::vector<int64_t> used = h.slot_mesh;
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  if (!used.empty() && used.front() < 0) used.erase(used.begin());
  for (int64_t mesh : used) {
    bool found = false;
    for (const Hedgehog& p : parts) {
      auto it = std::lower_bound(p.config_mesh.begin(), p.config_mesh.end(), mesh);
      if (it == p.config_mesh.end() || *it != mesh) continue;
      const size_t r = static_cast<size_t>(it - p.config_mesh.begin());
      h.config_mesh.push_back(mesh);
      h.configs.insert(h.configs.end(), &p.configs[r * n], &p.configs[r * n] + n);
      h.tip_pos.insert(h.tip_pos.end(), &p.tip_pos[r * 3], &p.tip_pos[r * 3] + 3);
      found = true;
      break;
    }
    if (!found) throw internal_error("merge_hedgehogs: a slot's configuration is missing from its part");
  }
  for (const Hedgehog& p : parts) {
    h.counts.mesh = p.counts.mesh;
    h.counts.shard_mesh += p.counts.shard_mesh;
    h.counts.binned += p.counts.binned;
    h.counts.used += p.counts.used;
    h.counts.evaluated += p.counts.evaluated;
    h.counts.solves += p.counts.solves;
    h.counts.fallback += p.counts.fallback;
  }
  return h;
}

}  // namespace throwkit
