// Building a velocity hedgehog (report Alg. 1 mobile, Alg. 3 fixed base): mesh the joints, bin
// each configuration's tip into (d, z) cells by a position-only FK, filter by the smallest
// singular value of the linear-velocity Jacobian, then for every (phi, gamma) direction keep the
// configurations with the highest maximum tip speed. See docs/hedgehog.md.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "throwkit/hedgehog/hedgehog_grid.hpp"
#include "throwkit/robot/joint_mesh.hpp"
#include "throwkit/robot/revolute_chain.hpp"
#include "throwkit/robot/robot.hpp"
#include "throwkit/scene/motion_clearance.hpp"
#include "throwkit/scene/scene.hpp"

namespace throwkit {

class Progress;

//! pinv: the report's LP, dq = s J+ u in the box (closed form); full: any dq with Jv dq = s u.
enum class HedgehogLp { pinv, full };
const char* lp_name(HedgehogLp lp);

//! Which Jacobian --sv-min tests: the 6 x n geometric Jacobian (the report's
//! FilterBySingularValue; reproduces its configuration count) or only its 3 x n linear rows.
enum class SvJacobian { full, linear };
const char* sv_jacobian_name(SvJacobian j);

//! Every option of a build (hedgehog-build's command line).
struct HedgehogOptions {
  HedgehogGrid grid;               //!< key grid and kind
  Binning bin = Binning::nearest;  //!< how tips are grouped into (d, z) cells
  double tol = 0.01;               //!< tolerance binning: |z - Z_i| < tol, |d - D_j| < tol [m]
  double dq = 0.3;                 //!< mesh step [rad]
  double joint_margin = 0;         //!< the mesh stays this far inside every position limit [rad]
  std::vector<int> mesh_joints;    //!< chain joints to mesh (0-based); empty = select_mesh_joints
  double sv_min = 0.1;             //!< drop configs whose Jacobian has a singular value below this
  SvJacobian sv_jacobian = SvJacobian::full;  //!< the Jacobian sv_min is tested on
  HedgehogLp lp = HedgehogLp::full;
  bool cartesian_limit = true;     //!< cap vmax at the limits profile's Cartesian speed
  //! Release speeds the arm can reach from rest and brake from: each meshed joint's speed bound is
  //! min(dq_max_i, sqrt(2 ddq_max_i d_i)), d_i the distance to its nearer position limit (held
  //! joints, set online, keep dq_max_i). Needs the profile's accelerations (prepare_hedgehog);
  //! false: constant bounds dq_max_i, the report's model.
  bool stoppable = false;
  //! Cap each kept configuration's speed so that the tip's own acceleration at release, J̇(q) q̇
  //! (it grows with the speed squared), stays within the profile's Cartesian acceleration limits,
  //! translation and rotation: a release faster than that would need a joint acceleration the
  //! approach cannot hold (docs/hedgehog.md). Needs the profile (prepare_hedgehog with it).
  bool accel_cap = false;
  //! Leave out configurations in which an arm shape comes within `clearance` of the mount block
  //! (its footprint widened to the square that holds it at every turn of joint 1, which the query
  //! sets online) or of another arm shape (docs/hedgehog.md); false: every configuration, as the
  //! report.
  bool scene = false;
  scene::Mount mount;
  double clearance = scene::kDefaultClearance;
  std::vector<scene::NamedCapsule> arm_shapes;  //!< from a collision file (none: the defaults)
  std::string collision_file;                   //!< its path, recorded
  int keep = 1;                    //!< best configurations kept per cell (K)
  int threads = 0;                 //!< worker threads; 0 = all cores
  int shard = 1, shards = 1;       //!< build shard K of N (1-based), see mesh_shard.hpp
};

//! How much work a build did (metadata; shards add up except `evaluated` and `solves`).
struct HedgehogCounts {
  int64_t mesh = 0;        //!< configurations in the whole mesh
  int64_t shard_mesh = 0;  //!< configurations in this shard's part of the mesh
  int64_t binned = 0;      //!< (configuration, cell) pairs whose tip landed in a cell
  int64_t used = 0;        //!< of these, the ones passing the singular-value filter
  int64_t evaluated = 0;   //!< (configuration, cell, direction) triples considered (used x directions)
  int64_t solves = 0;      //!< full-LP solves actually run (the rest were pruned by bounds)
  int64_t fallback = 0;    //!< primal recoveries that needed the general simplex (FullSpeedLp)
};

//! What a build fixes before it starts.
struct HedgehogSetup {
  RevoluteChain chain;                  //!< fast FK of the whole chain
  JointSelection selection;             //!< meshed and held joints
  JointMesh mesh;
  std::vector<std::string> joint_names;
  Eigen::VectorXd dq_limit;             //!< joint speed limits m [rad/s]: |dq_i| <= m_i
  Eigen::VectorXd ddq_limit;            //!< with HedgehogOptions::stoppable: joint accelerations [rad/s^2]
  Eigen::VectorXd q_min, q_max;         //!< joint position limits [rad]
  //! With HedgehogOptions::scene: the static check of a configuration, and the boxes it checks.
  std::shared_ptr<const scene::ClearanceChecker> scene_check;
  std::vector<scene::Aabb> scene_boxes;
  double cap = std::numeric_limits<double>::infinity();  //!< vmax cap [m/s]
  //! With HedgehogOptions::accel_cap: the profile's Cartesian acceleration limits [m/s^2, rad/s^2]
  double cart_accel = std::numeric_limits<double>::infinity(), rot_accel = std::numeric_limits<double>::infinity();
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();  //!< d and azimuth are measured from here
  std::vector<std::pair<int64_t, int64_t>> shard_runs;  //!< this shard's mesh index runs [begin, end)
  int64_t shard_size = 0;               //!< configurations in shard_runs
  uint64_t memory_estimate = 0;         //!< upper bound of the build's peak memory [bytes]
};

//! Chain, mesh and estimate for `opt`. cart_speed_max is the limits profile's [m/s].
//! Throws ValueError for bad options (dq <= 0, shard out of range, empty range, ...; field = the
//! option's member), input_error for a robot that cannot be used (no vertical first joint for
//! the fixed kind, ...).
HedgehogSetup prepare_hedgehog(const RobotModel& robot, double cart_speed_max, const HedgehogOptions& opt);
//! The same with the profile's joint accelerations, which HedgehogOptions::stoppable needs (one
//! per joint; else input_error naming joint_acceleration_max).
HedgehogSetup prepare_hedgehog(const RobotModel& robot, const LimitsProfile& profile, const HedgehogOptions& opt);
//! The same with the accelerations given (empty: none).
HedgehogSetup prepare_hedgehog(const RobotModel& robot, double cart_speed_max, const HedgehogOptions& opt,
                               const Eigen::VectorXd& ddq_max);

//! A hedgehog in memory: slots are (position cell, direction, k) in C order, k fastest.
struct Hedgehog {
  HedgehogGrid grid;
  int keep = 1;
  int dof = 0;
  std::vector<double> vmax;          //!< [slots] best speed [m/s]; 0 in an empty slot
  std::vector<int64_t> slot_mesh;    //!< [slots] mesh index of the slot's configuration; -1 empty
  std::vector<double> dq_max;        //!< [slots x dof] joint velocity reaching vmax [rad/s]
  std::vector<int64_t> config_mesh;  //!< [M] distinct mesh indices used, ascending
  std::vector<double> configs;       //!< [M x dof] joint positions [rad]
  std::vector<double> tip_pos;       //!< [M x 3] tip positions [m]
  HedgehogCounts counts;

  int64_t slots() const { return static_cast<int64_t>(vmax.size()); }
  //! Slot -> row of configs (-1 for an empty slot).
  std::vector<int32_t> config_index() const;
};

//! Candidate configurations of every (d, z) cell: mesh indices of cell c, ascending, are
//! mesh[offset[c] .. offset[c+1]) (before the singular-value filter).
struct CellCandidates {
  std::vector<int64_t> offset;  //!< [position_cells + 1]
  std::vector<int64_t> mesh;    //!< [pairs]
};

//! Phase 1 of the build: position-only FK of the shard's part of the mesh, binned by opt.bin.
CellCandidates bin_mesh(const HedgehogSetup& setup, const HedgehogOptions& opt, Progress* progress = nullptr);

//! Runs the build. progress (may be null) gets two phases: binning and directions.
Hedgehog build_hedgehog(const HedgehogSetup& setup, const HedgehogOptions& opt, Progress* progress = nullptr);

//! Slot-wise merge of shards of one build (same grid, keep, dof; disjoint parts of the mesh): the
//! K best by (vmax descending, mesh index ascending), as an unsharded build picks them.
Hedgehog merge_hedgehogs(const std::vector<Hedgehog>& parts);

}  // namespace throwkit
