// flip-solve's core (report §4.1, eq. 4.1): for a release configuration q, the smallest-‖q̇‖₁
// joint velocity that throws a bottle so it lands at a given height and pitch (upright by
// default), optionally at a given distance. The bottle is the two-mass rod of bottle.hpp: its
// COM flies the parabola at constant θ̇ (node 1, the gripped top, is the tip). Outer 1-D search
// over the COM's vertical speed (flip_problem.hpp), an LP in v_r (and q̇ for --lp full) inside.
// Conventions and derivation: docs/flip.md.
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/flip/bottle.hpp"
#include "throwkit/flip/flip_problem.hpp"
#include "throwkit/robot/robot.hpp"

namespace throwkit {

class Progress;

//! Which LP: pinv (report: q̇ = J⁺ u, affine in v_r) or full (J q̇ = u, q̇ free in the box).
enum class FlipLp { pinv, full };
//! "pinv" / "full".
const char* flip_lp_name(FlipLp lp);
//! How the pinv LP is solved: exact closed form of the 1-D L1 problem, or the dense simplex.
enum class FlipPinvSolver { closed, simplex };
//! "closed" / "simplex".
const char* pinv_solver_name(FlipPinvSolver s);

//! What is asked of a flip. Heights in the base frame [m], angles [rad].
struct FlipOptions {
  FlipLp lp = FlipLp::pinv;
  FlipPinvSolver pinv_solver = FlipPinvSolver::closed;
  bool cart_speed_limit = true;  //!< |v| <= cart_speed_max at release
  bool cart_rot_limit = true;    //!< |ω| <= cart_rot_speed_max at release
  double cart_speed_max = INFINITY;      //!< [m/s] (from the limits profile)
  double cart_rot_speed_max = INFINITY;  //!< [rad/s] (from the limits profile)
  double land_z = 0.0;           //!< height of the landing surface [m]
  double land_pitch = -M_PI / 2; //!< bottle pitch at landing; −π/2 = upright [rad]
  std::optional<double> land_x;  //!< landing distance of the bottle top from the base z axis [m]
  FlipTurn turn = FlipTurn::automatic;
  Eigen::Vector3d bottle_axis = Eigen::Vector3d::UnitZ();  //!< top -> base, in the tip frame
  double max_axis_tilt = 0.01;   //!< bottle axis allowed out of the throwing plane [rad]
  BottleParams bottle;           //!< geometry (height term), COM offset and gravity
  bool point_mass = false;       //!< report's model: node 1 itself flies the parabola
  std::optional<BottleForce> release_force;  //!< --release-impulse: force in plane coordinates
  int vz_grid = 16;              //!< outer search grid points
  double vz_tol = 1e-6;          //!< golden-section bracket at the end, >= 1e-9 [m/s]

  //! Throws ValueError naming the quantity (vz_grid < 2, vz_tol < 1e-9, caps <= 0, gravity <= 0,
  //! the bottle's and the release force's values, ...).
  void validate() const;
  //! Height of node 1 (the gripped top) above the landing surface at touchdown with pitch
  //! land_pitch: −bottle_lowest_y of a bottle with its top at the origin [m].
  double grip_height() const;
};

//! One solved flip. Release twist (what J q̇ gives) in the throwing plane at the tip.
struct FlipSolution {
  bool feasible = false;
  std::string reason;       //!< why not, when !feasible
  Eigen::VectorXd q, dq;    //!< release configuration [rad], joint velocity [rad/s]
  double v_r = 0, v_z = 0, omega = 0;  //!< release twist [m/s, m/s, rad/s]
  double flight_time = 0;   //!< [s]
  double land_x = 0;        //!< bottle-top distance from the base axis at touchdown [m]
  double land_z = 0;        //!< height of the bottle's lowest point at touchdown [m]
  double peak_dq_ratio = 0; //!< max_i |dq_i| / dq_max_i
  double cart_speed = 0;    //!< |v| at release [m/s]
  double cost = 0;          //!< ‖dq‖₁ [rad/s]
  ThrowPlane plane;         //!< release plane, tip position and pitch
  double delta_theta = 0;   //!< rotation in flight [rad]
  double dh = 0;            //!< drop of the COM to its height at touchdown [m]
  //! The free flight (extrapolated back to release when a release force acts): COM velocity
  //! [m/s] and θ̇ [rad/s]; without a release force flight_omega == omega.
  double flight_v_r = 0, flight_v_z = 0, flight_omega = 0;
  int evaluations = 0;      //!< inner LP solves
};

//! The bottle's state at release in bottle-sim's terms (node 1 = tip, throwing plane): what
//! `bottle-sim --state` replays (without the release force, which bottle-sim adds itself).
BottleState release_state(const FlipSolution& s);

//! Solver for one robot; not thread-safe (one object per thread; robot must outlive it).
class FlipSolver {
 public:
  FlipSolver(const RobotModel& robot, const FlipOptions& options);
  ~FlipSolver();
  FlipSolver(FlipSolver&&) noexcept;

  //! Solves eq. 4.1 at q (size dof, finite, within the position limits: else ValueError "q").
  FlipSolution solve(const Eigen::VectorXd& q);

  //! Prepares q (FK, Jacobian) and then evaluates the inner LP at one vertical speed of the
  //! bottle's centre of mass at release (the outer search variable, docs/flip.md): the optimal
  //! ‖q̇‖₁, +inf when infeasible; `out` (when given) receives the full solution at that v_z.
  //! For tests and brute-force scans.
  double cost_at(const Eigen::VectorXd& q, double v_cz, FlipSolution* out = nullptr);

  const FlipOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

//! CSV column names: q1..qn, dq1..dqn, v_r, v_z, omega, flight_time, land_x, land_z,
//! peak_dq_ratio, cart_speed.
std::vector<std::string> flip_columns(int dof);
//! One row in flip_columns order.
std::vector<double> flip_row(const FlipSolution& s);

//! Configurations base_q with the listed joints (1-based) swept over their position limits,
//! q_min + k·step <= q_max; the last listed joint varies fastest. Throws ValueError for a
//! joint out of range, a repeated joint, step <= 0, or a base_q of the wrong size, and
//! ValueError "max_memory" (with the estimate) when the grid would need more than max_memory
//! bytes (sizes are computed in floating point first, so a tiny step cannot overflow).
std::vector<Eigen::VectorXd> flip_grid(const RobotModel& robot, const Eigen::VectorXd& base_q,
                                       const std::vector<int>& joints, double step,
                                       uint64_t max_memory = 4ULL << 30);
//! Memory estimate of one grid configuration through solve and CSV [bytes].
double flip_bytes_per_configuration(int dof);

//! The values of the joints a grid does not sweep when none are given: 0, and π/4 for the last
//! joint (the report's q7 = π/4) [rad].
Eigen::VectorXd flip_default_base_q(int dof);
//! The release force compensated by default with --release-impulse: 1 N along the plane's x
//! on node 1 (the gripped top) for 0.02 s.
BottleForce default_release_force();

//! Solves every configuration (rows of qs), on `threads` threads (0 = every core, the core
//! thread pool); results in input order and the same for any thread count. `progress`, when
//! given, gets add(n) as chunks of n configurations finish (the caller starts its phase).
std::vector<FlipSolution> flip_solve_all(const RobotModel& robot, const FlipOptions& options,
                                         const std::vector<Eigen::VectorXd>& qs, int threads,
                                         Progress* progress = nullptr);

}  // namespace throwkit
