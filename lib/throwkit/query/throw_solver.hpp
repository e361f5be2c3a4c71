// Turning a hedgehog answer into an exact throw: from the configuration's true tip, turn
// joint 1 (when the method allows) so the throw points at the box, find the release speed at
// the given pitch that lands exactly on the box (closed form for gravity, shooting for drag),
// turn joint 7 so the gripper opening faces the velocity, and find the joint velocity with the
// lowest peak |dq_i| / dq_max_i that produces it (full speed LP; an LP with a box on the
// angular velocity when the rotation cap binds). Uses the fast revolute chain; ThrowChecker
// verifies the result by an independent path.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "throwkit/flight/flight.hpp"
#include "throwkit/robot/revolute_chain.hpp"

namespace throwkit::query {

//! Why a candidate did not become a throw.
enum class Drop : int {
  geometry,        //!< the box cannot be reached at this yaw/pitch from this tip
  joint1_limit,    //!< turning joint 1 towards the box leaves its position limits
  ascending,       //!< the object would pass the box height on the way up
  palm,            //!< the velocity points into the palm
  joint7_limit,    //!< turning joint 7 to face the velocity leaves its limits
  joint_speed,     //!< no joint velocity within the limits produces the release velocity
  cartesian_speed, //!< the release speed is above the Cartesian speed cap
  rotation_speed,  //!< the tip's rotation rate cannot stay within the rotation cap
  stoppable,       //!< (not used by the solver, which bounds dq by it; named for the checker)
  verification,    //!< the independent re-flight missed by more than the tolerance
  count_
};
constexpr int kDrops = static_cast<int>(Drop::count_);
//! "geometry", "joint1_limit", ...
const char* drop_name(Drop d);

//! Every limit a throw must respect.
struct ThrowLimits {
  Eigen::VectorXd q_min, q_max;  //!< joint position limits [rad]
  Eigen::VectorXd dq_max;        //!< joint speed limits [rad/s]
  double speed_cap = std::numeric_limits<double>::infinity();     //!< tip speed cap [m/s]
  double rotation_cap = std::numeric_limits<double>::infinity();  //!< tip rotation-rate cap [rad/s]
  //! Joint acceleration limits [rad/s^2]; when given (one per joint), a release must be
  //! stoppable: |dq_i| <= sqrt(2 ddq_max_i d_i), d_i the distance to joint i's nearer position
  //! limit — the arm can neither arrive at nor brake from a faster release within its limits.
  Eigen::VectorXd ddq_max;
};

//! Speed bound of each joint at configuration q: dq_max, lowered to the stoppable speed when
//! limits.ddq_max is given.
Eigen::VectorXd release_speed_bound(const ThrowLimits& limits, const Eigen::VectorXd& q);

//! How joint 1 is chosen.
enum class Aim {
  turn_joint1,  //!< turn joint 1 so the throw with yaw phi lands on the box (fixed base, §2.2)
  as_is,        //!< keep the configuration; the throw points straight from the tip at the box (§2.1)
};

//! An exact throw.
struct Throw {
  Eigen::VectorXd q, dq;        //!< release configuration [rad] and joint velocity [rad/s]
  Eigen::Vector3d release;      //!< tip position at release, base frame [m]
  Eigen::Vector3d velocity;     //!< tip velocity at release [m/s]
  double flight_time = 0;       //!< release to landing [s]
  double landing_speed = 0;     //!< speed at the box [m/s]
  double max_speed = 0;         //!< fastest tip speed along the velocity's direction within the joint limits [m/s]
  double margin = 0;            //!< min(max_speed, speed cap) - speed [m/s]
  double peak_dq_ratio = 0;     //!< max_i |dq_i| / dq_max_i (the joint speed limits, not the stoppable bound)
  //! false: dq holds every limit but its peak ratio may not be the lowest (a rotation-capped
  //! throw solved with lowest_peak = false; ThrowSolver::lower_peak finishes it)
  bool peak_lowest = true;
  double land_err = std::numeric_limits<double>::quiet_NaN();  //!< set by ThrowChecker [m]
};

//! What a caller may already know about a configuration (a hedgehog stores its tip; a query
//! keeps the trigonometry of the configurations it has seen).
struct ConfigFacts {
  Eigen::Vector3d tip;              //!< tip position [m]
  const double* cos_sin = nullptr;  //!< cos q_i, sin q_i interleaved (dof pairs), or none
};

//! The solver; holds LP workspaces, so one object per thread.
class ThrowSolver {
 public:
  ThrowSolver(const RevoluteChain& chain, const ThrowLimits& limits, const flight::Model& flight,
              const Eigen::Vector2d& axis_xy);
  ~ThrowSolver();
  ThrowSolver(ThrowSolver&&) noexcept;

  //! Exact throw of configuration q (dof values) at a box `target` (base frame) with yaw phi
  //! (relative to the outward radial direction through the tip, used by turn_joint1) and
  //! pitch gamma [rad]. Small moves of the pitch (within +-pitch_slack) are tried when the
  //! exact pitch is infeasible. Returns false and sets *why when no throw exists. `known`, when
  //! given, holds facts of q the caller already has (same values, computed once).
  //! The joint velocity is the one with the lowest peak ratio; with lowest_peak = false, a
  //! throw whose first choice breaks the rotation cap gets any dq within every limit instead
  //! (Throw::peak_lowest false; its margin is the same): the min-peak LP, the dearest step,
  //! then runs only for the throws a caller keeps (lower_peak).
  bool solve(const double* q, const Eigen::Vector3d& target, double phi, double gamma, Aim aim,
             double pitch_slack, Throw& out, Drop* why, const ConfigFacts* known = nullptr,
             bool lowest_peak = true);

  //! Replaces a throw's dq by the lowest-peak one (nothing to do when t.peak_lowest). False,
  //! with t unchanged, when that LP fails (t's dq still holds every limit).
  bool lower_peak(Throw& t);

  //! Forget what earlier solves left behind (the LPs' warm-start bases, the infeasibility
  //! proofs). A caller that does this before each target gets throws that depend on that
  //! target alone, not on the targets solved before it (a split batch gives the same rows).
  void forget();

  //! Release speed [m/s] at pitch gamma from height h above the box over horizontal distance r,
  //! flight time and landing speed; false when the box is unreachable at that pitch or is met
  //! on the way up.
  bool release_speed(double r, double h, double gamma, double* v, double* t, double* v_land, Drop* why) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace throwkit::query
