// hedgehog build on small Panda grids, every result re-derived independently: KDL FK and
// Jacobian (Kinematics), Eigen's pseudo-inverse + max_speed_pinv, the general simplex
// (LpSimplex) for the full LP, brute-force binning.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "throwkit/core/error.hpp"
#include "throwkit/hedgehog/hedgehog_build.hpp"
#include "throwkit/hedgehog/hedgehog_file.hpp"
#include "throwkit/hedgehog/mesh_shard.hpp"
#include "throwkit/robot/kinematics.hpp"
#include "throwkit/lp/lp_simplex.hpp"
#include "throwkit/robot/robot.hpp"
#include "throwkit/lp/velocity_lp.hpp"

using namespace throwkit;

namespace {

const std::string kPanda = std::string(THROWKIT_SHARE_DIR) + "/robots/panda.urdf";
const std::string kLimits = std::string(THROWKIT_SHARE_DIR) + "/robots/panda.limits";
constexpr double kCap = 1.7;  // the Panda profile's Cartesian speed [m/s]

const RobotModel& panda() {
  static const RobotModel r = RobotModel::load(kPanda, "panda_link0", "panda_grasptarget");
  return r;
}

HedgehogOptions small_options() {
  HedgehogOptions o;
  o.grid.kind = HedgehogKind::fixed;
  o.grid.d = GridAxis{0.2, 0.1, 7};
  o.grid.z = GridAxis{0.2, 0.1, 7};
  o.grid.phi = GridAxis{-M_PI / 3, M_PI / 6, 5};
  o.grid.gamma = GridAxis{20 * M_PI / 180, 25 * M_PI / 180, 3};
  o.dq = 0.6;
  o.sv_min = 0.1;
  o.threads = 2;
  o.cartesian_limit = false;
  return o;
}

Hedgehog build(const HedgehogOptions& o) { return build_hedgehog(prepare_hedgehog(panda(), kCap, o), o); }

// max s: Jv dq = s u, |dq| <= m, 0 <= s <= cap, by the general simplex, cold.
double simplex_speed(const Eigen::Matrix<double, 3, Eigen::Dynamic>& Jv, const Eigen::Vector3d& u,
                     const Eigen::VectorXd& m, double cap) {
  const int n = static_cast<int>(m.size());
  LpProblem lp(3, n + 1);
  lp.A.leftCols(n) = Jv;
  lp.A.col(n) = -u;
  lp.c.setZero();
  lp.c(n) = 1;
  lp.lower.head(n) = -m;
  lp.upper.head(n) = m;
  lp.lower(n) = 0;
  lp.upper(n) = cap;
  LpSimplex solver(3, n + 1);
  const LpResult r = solver.solve(lp, false);
  EXPECT_EQ(r.status, LpStatus::optimal);
  return r.objective;
}

struct SlotKey {
  int64_t id, iz, iphi, igamma, k;
};
SlotKey key_of(const HedgehogGrid& g, int keep, int64_t slot) {
  SlotKey s;
  s.k = slot % keep;
  int64_t r = slot / keep;
  s.igamma = r % g.gamma.count;
  r /= g.gamma.count;
  s.iphi = r % g.phi.count;
  r /= g.phi.count;
  s.iz = r % g.z.count;
  s.id = r / g.z.count;
  return s;
}

// Independent value of one (configuration, direction) from KDL kinematics.
double independent_speed(Kinematics& kin, const Eigen::VectorXd& q, double phi, double gamma, HedgehogLp lp,
                         double cap, Eigen::Vector3d* u_out = nullptr,
                         Eigen::Matrix<double, 3, Eigen::Dynamic>* Jv_out = nullptr) {
  const Eigen::Vector3d p = kin.position(q);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, q.size());
  kin.jacobian(q, J);
  const Eigen::Matrix<double, 3, Eigen::Dynamic> Jv = J.topRows<3>();
  const double psi = std::atan2(p.y(), p.x()) + phi;
  const Eigen::Vector3d u(std::cos(gamma) * std::cos(psi), std::cos(gamma) * std::sin(psi), std::sin(gamma));
  if (u_out) *u_out = u;
  if (Jv_out) *Jv_out = Jv;
  const Eigen::VectorXd& m = panda().limits().dq_max;
  if (lp == HedgehogLp::pinv) {
    const Eigen::MatrixXd pinv = Jv.completeOrthogonalDecomposition().pseudoInverse();
    const Eigen::VectorXd w = pinv * u;
    return std::min(cap, max_speed_pinv(w, -m, m));
  }
  return simplex_speed(Jv, u, m, cap);
}

// Every stored slot re-derived: tip position, cell membership, filter, vmax, dq_max.
// Smallest singular value of the Jacobian the --sv-min filter tests (KDL, SVD).
double filter_singular_value(Kinematics& kin, const Eigen::VectorXd& q, SvJacobian which) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, q.size());
  kin.jacobian(q, J);
  const Eigen::MatrixXd M = which == SvJacobian::full ? Eigen::MatrixXd(J) : Eigen::MatrixXd(J.topRows<3>());
  return Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues().minCoeff();
}

void check_hedgehog(const Hedgehog& h, const HedgehogOptions& o) {
  Kinematics kin(panda());
  const HedgehogGrid& g = h.grid;
  const double cap = o.cartesian_limit ? kCap : std::numeric_limits<double>::infinity();
  const Eigen::VectorXd& m = panda().limits().dq_max;
  const std::vector<int32_t> idx = h.config_index();
  int64_t filled = 0;
  for (int64_t slot = 0; slot < h.slots(); ++slot) {
    if (h.slot_mesh[slot] < 0) {
      EXPECT_EQ(h.vmax[slot], 0.0);
      EXPECT_EQ(idx[slot], -1);
      continue;
    }
    ++filled;
    const SlotKey s = key_of(g, h.keep, slot);
    const Eigen::Map<const Eigen::VectorXd> q(&h.configs[idx[slot] * h.dof], h.dof);
    const Eigen::Vector3d p = kin.position(q);
    EXPECT_LT((p - Eigen::Map<const Eigen::Vector3d>(&h.tip_pos[idx[slot] * 3])).norm(), 1e-9);
    // In its cell by the binning rule.
    const double dd = std::hypot(p.x(), p.y()), z = p.z();
    if (o.bin == Binning::tolerance) {
      EXPECT_LT(std::abs(z - g.z.value(s.iz)), o.tol);
      if (g.kind == HedgehogKind::fixed) {
        EXPECT_LT(std::abs(dd - g.d.value(s.id)), o.tol);
      }
    } else {
      EXPECT_LE(std::abs(z - g.z.value(s.iz)), 0.5 * g.z.step + 1e-12);
      if (g.kind == HedgehogKind::fixed) {
        EXPECT_LE(std::abs(dd - g.d.value(s.id)), 0.5 * g.d.step + 1e-12);
      }
    }
    Eigen::Vector3d u;
    Eigen::Matrix<double, 3, Eigen::Dynamic> Jv;
    const double v = independent_speed(kin, q, g.phi.value(s.iphi), g.gamma.value(s.igamma), o.lp, cap, &u, &Jv);
    EXPECT_GE(filter_singular_value(kin, q, o.sv_jacobian), o.sv_min);
    EXPECT_NEAR(h.vmax[slot], v, 1e-9 * std::max(1.0, v)) << slot;
    const Eigen::Map<const Eigen::VectorXd> dq(&h.dq_max[slot * h.dof], h.dof);
    EXPECT_LT((Jv * dq - h.vmax[slot] * u).norm(), 1e-9) << slot;
    for (int i = 0; i < h.dof; ++i) EXPECT_LE(std::abs(dq(i)), m(i) * (1 + 1e-9)) << slot;
  }
  EXPECT_GT(filled, h.slots() / 4);  // the grid is mostly reachable
}

void expect_same_arrays(const Hedgehog& a, const Hedgehog& b) {
  EXPECT_EQ(a.vmax, b.vmax);
  EXPECT_EQ(a.slot_mesh, b.slot_mesh);
  EXPECT_EQ(a.dq_max, b.dq_max);
  EXPECT_EQ(a.config_mesh, b.config_mesh);
  EXPECT_EQ(a.configs, b.configs);
  EXPECT_EQ(a.tip_pos, b.tip_pos);
}

std::string temp_dir() {
  char tmpl[] = "/tmp/test_hedgehog.XXXXXX";
  const char* d = mkdtemp(tmpl);
  EXPECT_NE(d, nullptr);
  return d ? d : "/tmp";
}

}  // namespace

TEST(HedgehogBuild, EverySlotReDerivedPinvAndFull) {
  HedgehogOptions o = small_options();
  o.lp = HedgehogLp::pinv;
  const Hedgehog pinv = build(o);
  check_hedgehog(pinv, o);
  o.lp = HedgehogLp::full;
  const Hedgehog full = build(o);
  check_hedgehog(full, o);
  // Same candidates; full allows null-space motion, so every cell is at least as fast.
  int faster = 0;
  for (int64_t s = 0; s < full.slots(); ++s) {
    EXPECT_GE(full.vmax[s], pinv.vmax[s] * (1 - 1e-12)) << s;
    EXPECT_EQ(full.slot_mesh[s] < 0, pinv.slot_mesh[s] < 0);
    if (full.vmax[s] > pinv.vmax[s] * 1.01) ++faster;
  }
  EXPECT_GT(faster, 0);
}

TEST(HedgehogBuild, LinearRowsFilterKeepsASupersetOfTheFullJacobianFilter) {
  // Cauchy interlacing: Jv Jv^T is a principal block of J J^T, so sigma_min(Jv) >= sigma_min(J).
  HedgehogOptions o = small_options();
  o.sv_jacobian = SvJacobian::linear;
  const Hedgehog lin = build(o);
  check_hedgehog(lin, o);
  o.sv_jacobian = SvJacobian::full;
  const Hedgehog full = build(o);
  EXPECT_EQ(lin.counts.binned, full.counts.binned);
  EXPECT_GT(full.counts.used, 0);
  EXPECT_LT(full.counts.used, lin.counts.used);
  for (int64_t s = 0; s < full.slots(); ++s) EXPECT_LE(full.vmax[s], lin.vmax[s] * (1 + 1e-12)) << s;
}

TEST(HedgehogBuild, CapIsTheMinimumOfCapAndUncappedFull) {
  HedgehogOptions o = small_options();
  const Hedgehog uncapped = build(o);
  o.cartesian_limit = true;
  const Hedgehog capped = build(o);
  check_hedgehog(capped, o);
  int at_cap = 0;
  for (int64_t s = 0; s < capped.slots(); ++s) {
    EXPECT_NEAR(capped.vmax[s], std::min(kCap, uncapped.vmax[s]), 1e-12) << s;
    if (capped.vmax[s] == kCap) ++at_cap;
  }
  EXPECT_GT(at_cap, 0);
  EXPECT_LT(at_cap, capped.slots());
}

TEST(HedgehogBuild, EachSlotIsTheBruteForceMaximumOfItsCell) {
  HedgehogOptions o = small_options();
  const Hedgehog h = build(o);
  const HedgehogSetup setup = prepare_hedgehog(panda(), kCap, o);
  Kinematics kin(panda());
  const HedgehogGrid& g = o.grid;
  // All mesh configurations of three cells, found by KDL FK over the whole mesh.
  const int64_t cells[3] = {g.cell(3, 3), g.cell(5, 2), g.cell(1, 6)};
  std::map<int64_t, std::vector<Eigen::VectorXd>> members;
  Eigen::VectorXd q(setup.mesh.dof());
  for (int64_t i = 0; i < setup.mesh.size(); ++i) {
    setup.mesh.config(i, q.data());
    const Eigen::Vector3d p = kin.position(q);
    const double fd = std::round((std::hypot(p.x(), p.y()) - g.d.start) / g.d.step);
    const double fz = std::round((p.z() - g.z.start) / g.z.step);
    if (fd < 0 || fd >= g.d.count || fz < 0 || fz >= g.z.count) continue;
    const int64_t c = g.cell(static_cast<int64_t>(fd), static_cast<int64_t>(fz));
    if (c != cells[0] && c != cells[1] && c != cells[2]) continue;
    if (filter_singular_value(kin, q, o.sv_jacobian) >= o.sv_min) members[c].push_back(q);
  }
  for (int64_t c : cells) {
    ASSERT_FALSE(members[c].empty()) << c;
    for (int64_t dir = 0; dir < g.directions(); ++dir) {
      double best = 0;
      for (const auto& qq : members[c])
        best = std::max(best, independent_speed(kin, qq, g.phi.value(dir / g.gamma.count),
                                                g.gamma.value(dir % g.gamma.count), o.lp, INFINITY));
      EXPECT_NEAR(h.vmax[c * g.directions() + dir], best, 1e-9 * best) << c << " " << dir;
    }
  }
}

TEST(HedgehogBuild, ThreadCountAndShardsDoNotChangeTheArrays) {
  HedgehogOptions o = small_options();
  o.cartesian_limit = true;
  o.keep = 2;
  o.threads = 1;
  const Hedgehog one = build(o);
  o.threads = 3;
  expect_same_arrays(one, build(o));
  std::vector<Hedgehog> parts;
  const std::string dir = temp_dir();
  std::vector<std::string> paths;
  o.shards = 3;
  const Metadata meta0 = hedgehog_metadata(o, prepare_hedgehog(panda(), kCap, o), panda(), kLimits);
  for (int k = 1; k <= 3; ++k) {
    o.shard = k;
    o.threads = k;
    const HedgehogSetup setup = prepare_hedgehog(panda(), kCap, o);
    parts.push_back(build_hedgehog(setup, o));
    paths.push_back(dir + "/s" + std::to_string(k) + ".tkb");
    write_hedgehog(paths.back(), parts.back(), hedgehog_metadata(o, setup, panda(), kLimits), panda().joint_names());
  }
  EXPECT_EQ(parts[0].counts.shard_mesh + parts[1].counts.shard_mesh + parts[2].counts.shard_mesh, one.counts.mesh);
  const Hedgehog merged = merge_hedgehogs(parts);
  expect_same_arrays(one, merged);
  EXPECT_EQ(merged.counts.binned, one.counts.binned);
  EXPECT_EQ(merged.counts.used, one.counts.used);
  // Through files, in any order.
  HedgehogFile f = merge_hedgehog_files({paths[2], paths[0], paths[1]});
  expect_same_arrays(one, f.hedgehog);
  EXPECT_EQ(f.joint_names, panda().joint_names());
  // Refusals: a missing shard, a repeated shard.
  EXPECT_THROW(merge_hedgehog_files({paths[0], paths[1]}), Error);
  EXPECT_THROW(merge_hedgehog_files({paths[0], paths[1], paths[1]}), Error);
  // A shard of a build with different options.
  o.sv_min = 0.2;
  o.shard = 3;
  const HedgehogSetup other = prepare_hedgehog(panda(), kCap, o);
  const std::string odd = dir + "/odd.tkb";
  write_hedgehog(odd, build_hedgehog(other, o), hedgehog_metadata(o, other, panda(), kLimits), panda().joint_names());
  try {
    merge_hedgehog_files({paths[0], paths[1], odd});
    ADD_FAILURE() << "merged shards of different builds";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::bad_input);
    EXPECT_NE(std::string(e.what()).find("sv_min"), std::string::npos) << e.what();
  }
  for (const auto& p : paths) std::remove(p.c_str());
  std::remove(odd.c_str());
  rmdir(dir.c_str());
}

TEST(HedgehogBuild, FileRoundTrip) {
  HedgehogOptions o = small_options();
  o.lp = HedgehogLp::pinv;
  const HedgehogSetup setup = prepare_hedgehog(panda(), kCap, o);
  const Hedgehog h = build_hedgehog(setup, o);
  const std::string dir = temp_dir(), path = dir + "/h.tkb";
  write_hedgehog(path, h, hedgehog_metadata(o, setup, panda(), kLimits), panda().joint_names());
  const HedgehogFile f = read_hedgehog(path);
  expect_same_arrays(h, f.hedgehog);
  EXPECT_TRUE(f.hedgehog.grid == h.grid);
  std::map<std::string, std::string> meta(f.meta.begin(), f.meta.end());
  EXPECT_EQ(meta["lp"], "pinv");
  EXPECT_EQ(meta["robot_sha256"], panda().urdf_sha256());
  EXPECT_EQ(meta["mesh_size"], std::to_string(h.counts.mesh));
  EXPECT_EQ(meta["binned"], std::to_string(h.counts.binned));
  std::remove(path.c_str());
  rmdir(dir.c_str());
}

TEST(HedgehogBuild, ToleranceCandidatesAreSubsetsOfNearestAndMatchBruteForce) {
  HedgehogOptions o = small_options();
  o.grid.d = GridAxis{0.2, 0.05, 13};
  o.grid.z = GridAxis{0.2, 0.05, 13};
  o.dq = 0.45;
  o.bin = Binning::nearest;
  const HedgehogSetup setup = prepare_hedgehog(panda(), kCap, o);
  const CellCandidates near = bin_mesh(setup, o);
  o.bin = Binning::tolerance;
  o.tol = 0.01;
  const CellCandidates tol = bin_mesh(setup, o);
  // Brute force with KDL FK, skipping points within 1e-9 of a tolerance boundary.
  Kinematics kin(panda());
  std::map<int64_t, std::set<int64_t>> expect;
  std::set<int64_t> borderline;
  Eigen::VectorXd q(setup.mesh.dof());
  for (int64_t i = 0; i < setup.mesh.size(); ++i) {
    setup.mesh.config(i, q.data());
    const Eigen::Vector3d p = kin.position(q);
    const double dd = std::hypot(p.x(), p.y());
    for (int64_t id = 0; id < o.grid.d.count; ++id)
      for (int64_t iz = 0; iz < o.grid.z.count; ++iz) {
        const double ed = std::abs(dd - o.grid.d.value(id)), ez = std::abs(p.z() - o.grid.z.value(iz));
        if (std::abs(ed - o.tol) < 1e-9 || std::abs(ez - o.tol) < 1e-9) borderline.insert(i);
        if (ed < o.tol && ez < o.tol) expect[o.grid.cell(id, iz)].insert(i);
      }
  }
  int64_t total = 0;
  for (int64_t c = 0; c < o.grid.position_cells(); ++c) {
    const std::set<int64_t> n(near.mesh.begin() + near.offset[c], near.mesh.begin() + near.offset[c + 1]);
    std::set<int64_t> t(tol.mesh.begin() + tol.offset[c], tol.mesh.begin() + tol.offset[c + 1]);
    EXPECT_EQ(t.size(), static_cast<size_t>(tol.offset[c + 1] - tol.offset[c]));  // no duplicates
    EXPECT_TRUE(std::includes(n.begin(), n.end(), t.begin(), t.end())) << c;
    std::set<int64_t> e = expect[c];
    for (int64_t b : borderline) e.erase(b), t.erase(b);
    EXPECT_EQ(t, e) << c;
    total += static_cast<int64_t>(t.size());
  }
  EXPECT_GT(total, 100);
  // With subsets, tolerance vmax never exceeds nearest vmax.
  o.bin = Binning::nearest;
  const Hedgehog hn = build(o);
  o.bin = Binning::tolerance;
  const Hedgehog ht = build(o);
  check_hedgehog(ht, o);
  for (int64_t s = 0; s < hn.slots(); ++s) EXPECT_LE(ht.vmax[s], hn.vmax[s]) << s;
}

TEST(HedgehogBuild, KeepKIsSortedAndStartsWithTheBest) {
  HedgehogOptions o = small_options();
  const Hedgehog best = build(o);
  o.keep = 3;
  const Hedgehog h = build(o);
  check_hedgehog(h, o);
  ASSERT_EQ(h.slots(), best.slots() * 3);
  for (int64_t g = 0; g < best.slots(); ++g) {
    EXPECT_EQ(h.vmax[g * 3], best.vmax[g]);
    EXPECT_EQ(h.slot_mesh[g * 3], best.slot_mesh[g]);
    for (int k = 1; k < 3; ++k) {
      if (h.slot_mesh[g * 3 + k] < 0) continue;
      EXPECT_LE(h.vmax[g * 3 + k], h.vmax[g * 3 + k - 1]);
      EXPECT_NE(h.slot_mesh[g * 3 + k], h.slot_mesh[g * 3 + k - 1]);
    }
  }
}

TEST(HedgehogBuild, MobileKind) {
  HedgehogOptions o = small_options();
  o.grid.kind = HedgehogKind::mobile;
  const Hedgehog h = build(o);
  EXPECT_EQ(h.slots(), o.grid.z.count * o.grid.directions());
  check_hedgehog(h, o);
}

TEST(HedgehogBuild, BadOptions) {
  auto code = [](HedgehogOptions o) {
    try {
      prepare_hedgehog(panda(), kCap, o);
    } catch (const Error& e) {
      return e.code();
    }
    return Exit::ok;
  };
  HedgehogOptions o = small_options();
  EXPECT_EQ(code(o), Exit::ok);
  o.dq = 0;
  EXPECT_EQ(code(o), Exit::usage);
  o = small_options();
  o.shard = 3;
  o.shards = 2;
  EXPECT_EQ(code(o), Exit::usage);
  o = small_options();
  o.mesh_joints = {9};
  EXPECT_EQ(code(o), Exit::usage);
  o = small_options();
  o.joint_margin = 2.0;
  EXPECT_EQ(code(o), Exit::usage);
}

TEST(MeshShard, RowsPartitionTheMeshEvenly) {
  JointMesh mesh;
  mesh.joints = {1, 2, 4};
  mesh.start = {0, 0, 0};
  mesh.step = {0.1, 0.1, 0.1};
  mesh.count = {3, 4, 5};  // 12 rows of 5
  mesh.q_hold = Eigen::VectorXd::Zero(7);
  for (int N : {1, 2, 3, 5, 11, 12, 13, 40}) {
    std::vector<int> owner(60, 0);
    int64_t smallest = 60, largest = 0;
    for (int K = 1; K <= N; ++K) {
      const MeshRuns runs = mesh_shard_runs(mesh, K, N);
      for (size_t r = 0; r < runs.size(); ++r) {
        ASSERT_LT(runs[r].first, runs[r].second);
        if (r > 0) {
          EXPECT_LE(runs[r - 1].second, runs[r].first) << "runs not ascending";
        }
        if (N > 1) {  // whole rows, row r in shard (r mod N) + 1
          EXPECT_EQ(runs[r].first % 5, 0);
          EXPECT_EQ(runs[r].second - runs[r].first, 5);
          EXPECT_EQ(runs[r].first / 5 % N, K - 1);
        }
        for (int64_t i = runs[r].first; i < runs[r].second; ++i) ++owner[static_cast<size_t>(i)];
      }
      smallest = std::min(smallest, mesh_runs_size(runs));
      largest = std::max(largest, mesh_runs_size(runs));
    }
    for (int i = 0; i < 60; ++i) EXPECT_EQ(owner[i], 1) << "N " << N << ": index " << i;
    EXPECT_LE(largest - smallest, 5) << "N " << N;
  }
  // Nothing meshed: one configuration, in shard 1 of any N.
  JointMesh none;
  none.q_hold = Eigen::VectorXd::Zero(7);
  EXPECT_EQ(mesh_runs_size(mesh_shard_runs(none, 1, 3)), 1);
  EXPECT_EQ(mesh_runs_size(mesh_shard_runs(none, 2, 3)), 0);
}

// Stoppable speeds: every stored joint velocity of a meshed joint is within sqrt(2 ddq_max d),
// d the distance to the nearer limit, and the velocity still reaches vmax along its direction; no
// cell is faster than with constant speed bounds (the same configurations, smaller boxes).
TEST(HedgehogBuild, StoppableSpeedsLeaveRoomToBrake) {
  const LimitsProfile profile = LimitsProfile::load(kLimits);
  HedgehogOptions o = small_options();
  const Hedgehog constant = build(o);
  o.stoppable = true;
  const HedgehogSetup setup = prepare_hedgehog(panda(), profile.cart_speed_max, o, profile.ddq_max);
  const Hedgehog stop = build_hedgehog(setup, o);
  ASSERT_EQ(stop.slots(), constant.slots());
  const std::vector<int32_t> row = stop.config_index();
  const JointLimits& lim = panda().limits();
  std::vector<bool> meshed(7, false);
  for (int j : setup.selection.meshed) meshed[static_cast<size_t>(j)] = true;
  int slower = 0, used = 0;
  for (int64_t s = 0; s < stop.slots(); ++s) {
    EXPECT_LE(stop.vmax[s], constant.vmax[s] * (1 + 1e-9) + 1e-12) << s;
    if (stop.vmax[s] < constant.vmax[s] * 0.99) ++slower;
    if (row[static_cast<size_t>(s)] < 0) continue;
    ++used;
    const double* q = &stop.configs[static_cast<size_t>(row[static_cast<size_t>(s)]) * 7];
    const double* dq = &stop.dq_max[static_cast<size_t>(s) * 7];
    for (int i = 0; i < 7; ++i) {
      EXPECT_LE(std::abs(dq[i]), lim.dq_max(i) * (1 + 1e-9)) << s;
      if (!meshed[static_cast<size_t>(i)]) continue;
      const double room = std::min(q[i] - lim.q_min(i), lim.q_max(i) - q[i]);
      EXPECT_LE(std::abs(dq[i]), std::sqrt(2 * profile.ddq_max(i) * std::max(room, 0.0)) * (1 + 1e-9) + 1e-12)
          << "slot " << s << " joint " << i + 1;
    }
  }
  EXPECT_GT(used, 100);
  EXPECT_GT(slower, 0) << "no cell is bound by the room to brake: the test shows nothing";
  // without the accelerations the option is refused
  EXPECT_THROW(prepare_hedgehog(panda(), kCap, o), Error);
}
