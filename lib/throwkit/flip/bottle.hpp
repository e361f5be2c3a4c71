// Two-mass planar bottle of report §4.2: node 1 (m1, the gripped top end) at (x, y), node 2
// (m2, the water) at distance L along the rod angle θ; y up, gravity −g ŷ. Equations derived
// from the Lagrangian in docs/flip.md (with the symmetric mass matrix). Flight simulation
// with an external force on one node for t in [0, duration), landing by root finding on the
// lowest outline corner, and a planar impact model for the upright / toppled outcome.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace throwkit {

// ---- Model --------------------------------------------------------------------------------

//! Bottle parameters; defaults: half-filled 0.5 L bottle. Geometry along the axis
//! e = (cos θ, sin θ), which points from the top (node 1) to the base: the top (cap) is the
//! segment through node 1 normal to e, the base disc's centre is at node1 + height·e, node 2 at
//! node1 + length·e, i.e. (height − length) above the base. The outline is the 2·radius wide
//! rectangle between top and base (the neck is drawn as wide as the body). Upright: θ = −π/2.
struct BottleParams {
  double m1 = 0.032;      //!< node 1 (gripped top end) mass [kg]
  double m2 = 0.173;      //!< node 2 (water) mass [kg]
  double length = 0.20;   //!< node 1 to node 2 distance L [m]
  double height = 0.22;   //!< top to base distance along the axis [m], >= length
  double radius = 0.033;  //!< base radius [m] (outline half width)
  double gravity = 9.81;  //!< g [m/s^2], >= 0, acting along −y

  //! Throws ValueError naming the bad value: masses > 0, 0 < length <= height, radius > 0,
  //! gravity >= 0, all finite.
  void validate() const;
  double mass() const { return m1 + m2; }                         //!< m = m1 + m2 [kg]
  double inertia_com() const { return m1 * m2 / mass() * length * length; }  //!< μL² [kg m²]
  double com_offset() const { return m2 / mass() * length; }      //!< node 1 to COM along e [m]
};

//! Planar state: node 1 position and velocity, rod angle and rate.
struct BottleState {
  double x = 0, y = 0;    //!< node 1 position [m]
  double theta = 0;       //!< rod angle from +x toward +y [rad]
  double vx = 0, vy = 0;  //!< node 1 velocity [m/s]
  double omega = 0;       //!< dθ/dt [rad/s]
};

//! Constant external force on one node, active for t in [0, duration).
//! The release state of report Fig. 4.6: node 1 at the origin moving at (0.1, 2.0) m/s, rod
//! angle −2.49 rad turning at −5 rad/s (bottle-sim's default --state).
BottleState fig46_release_state();

struct BottleForce {
  double fx = 0, fy = 0;  //!< [N]
  double duration = 0;    //!< [s], >= 0
  int node = 1;           //!< 1 or 2

  //! Throws ValueError (fields force, force_duration, force_node) for a non-finite force,
  //! a negative duration or a node other than 1 or 2.
  void validate() const;
};

//! Symmetric mass matrix M(θ) for q = (x, y, θ).
Eigen::Matrix3d bottle_mass_matrix(const BottleParams& p, double theta);
//! Generalised force Q = J_nodeᵀ F of a force (fx, fy) [N] on node 1 or 2 at angle θ.
Eigen::Vector3d bottle_generalized_force(const BottleParams& p, double theta, double fx, double fy,
                                         int node);
//! Right-hand side b with M q̈ = b: gravity, centrifugal terms and Q (no force when f is null).
Eigen::Vector3d bottle_rhs(const BottleParams& p, const BottleState& s, const BottleForce* f);
//! q̈ = (ẍ, ÿ, θ̈) [m/s², rad/s²], closed-form solve of M q̈ = b.
Eigen::Vector3d bottle_accel(const BottleParams& p, const BottleState& s, const BottleForce* f);

Eigen::Vector2d bottle_node_position(const BottleParams& p, const BottleState& s, int node);  //!< [m]
Eigen::Vector2d bottle_node_velocity(const BottleParams& p, const BottleState& s, int node);  //!< [m/s]
Eigen::Vector2d bottle_com(const BottleParams& p, const BottleState& s);            //!< [m]
Eigen::Vector2d bottle_com_velocity(const BottleParams& p, const BottleState& s);   //!< [m/s]
//! Kinetic + potential energy (potential zero at y = 0) [J].
double bottle_energy(const BottleParams& p, const BottleState& s);
//! Linear momentum m v_com [kg m/s].
Eigen::Vector2d bottle_momentum(const BottleParams& p, const BottleState& s);
//! Angular momentum about the COM, μL² θ̇ [kg m²/s] (z component, counter-clockwise positive).
double bottle_angular_momentum_com(const BottleParams& p, const BottleState& s);
//! Outline corners: [0] top −n, [1] top +n, [2] base −n, [3] base +n, n = (−sin θ, cos θ) [m].
std::vector<Eigen::Vector2d> bottle_corners(const BottleParams& p, const BottleState& s);
//! Lowest y of the outline (min over the corners) [m].
double bottle_lowest_y(const BottleParams& p, const BottleState& s);
//! Angle between the axis and the downward vertical, in [0, π]: 0 when upright [rad].
double bottle_tilt(double theta);

// ---- Simulation ---------------------------------------------------------------------------

enum class BottleIntegrator { rk4, dopri };
//! "rk4" / "dopri".
const char* integrator_name(BottleIntegrator i);

struct BottleSample;

//! Dormand–Prince tolerances below this are below double precision: refused (field rtol).
constexpr double kBottleMinRtol = 1e-14;
//! An adaptive step shorter than this fraction of the simulated span stops the run (field rtol).
constexpr double kBottleMinStepFraction = 1e-13;

struct BottleSimOptions {
  BottleIntegrator integrator = BottleIntegrator::rk4;
  double dt = 1e-3;                 //!< RK4 step [s]
  double rtol = 1e-9, atol = 1e-12; //!< Dormand–Prince tolerances
  std::optional<double> t_end;      //!< stop time [s]
  std::optional<double> floor;      //!< floor height [m]: stop when the lowest corner reaches it
  double max_time = 60.0;           //!< safety stop when only a floor is given [s]
  bool record = false;              //!< keep one row per step in BottleSimResult::rows
  //! Called with every sample that record would keep (t = 0, each step, the landing), as it
  //! is computed: streams a trajectory without keeping it in memory.
  std::function<void(const BottleSample&)> on_sample;
  //! Throws ValueError (field dt, rtol, atol, t_end, floor, max_time, or stop for neither
  //! t_end nor floor) for a value out of its range.
  void validate() const;
};

//! One trajectory sample.
struct BottleSample {
  double t = 0;        //!< [s]
  BottleState state;
  double work = 0;     //!< ∫ F·v_node dt so far [J]
};

enum class BottleEvent { t_end, landed, max_time };

struct BottleSimResult {
  BottleSample final;               //!< state at t_end or at the landing instant
  BottleEvent event = BottleEvent::t_end;
  long steps = 0;                   //!< accepted integrator steps
  long rejected = 0;                //!< rejected Dormand–Prince trials
  std::vector<BottleSample> rows;   //!< t = 0 then one per step (when options.record)
};

//! Integrates the flight from s0 at t = 0. Steps end exactly on the force switch-off and on
//! t_end; on landing, the instant where bottle_lowest_y = floor is bisected inside the last step
//! by re-integrating from the step start. Throws ValueError when a value is out of its range
//! (field "floor" when s0 is not above the floor).
BottleSimResult bottle_simulate(const BottleParams& p, const BottleState& s0, const BottleForce& f,
                                const BottleSimOptions& o);

// ---- Landing ------------------------------------------------------------------------------

enum class BottleOutcome { upright, toppled };

//! What happens at touchdown (planar, no bounce, no slip; see docs/flip.md).
struct BottleLanding {
  BottleOutcome outcome = BottleOutcome::toppled;
  bool base_contact = false;   //!< the first contact corner is on the base
  int corner = 0;              //!< the pivot after the impacts: index into bottle_corners
  //! 1: the impact at the lowest corner decides; 2: the base came down flat on both corners (at
  //! once, or turning onto the second), and `corner` is where it pivots or stands.
  int impacts = 1;
  double tilt = 0;             //!< axis angle from the downward vertical [rad]
  double omega_after = 0;      //!< rate about the contact corner just after impact [rad/s]
  double kinetic_after = 0;    //!< ½ I_P ω'² after impact [J]
  double barrier = 0;          //!< m g (|r| − r_y): energy to lift the COM over the corner [J]
  bool com_inside = false;     //!< COM horizontally on the base side of the contact corner
};

//! Impact model: perfectly inelastic impact about the lowest corner P (angular momentum about
//! P conserved), then rotation about P. A base whose corners touch within 0.1 mm of each other, or
//! that turns about P onto the other corner Q (gravity included), lands flat: it stays if the
//! normal impulses that stop it on both corners are compressive, else it pivots on the corner
//! that takes the load (docs/flip.md). Toppled if P is a top corner, or the COM is outside P
//! and the rotation cannot bring it back over P, or it is inside and the rotation carries it over
//! P (½ I_P ω'² > barrier, moving toward P). Otherwise the base lands flat and stays: upright.
BottleLanding bottle_landing(const BottleParams& p, const BottleState& s);
//! Simple criterion: base corner lowest and tilt <= tol [rad].
BottleOutcome bottle_tilt_outcome(const BottleState& s, const BottleParams& p, double tol);

const char* to_string(BottleOutcome o);  //!< "upright" / "toppled"
const char* to_string(BottleEvent e);    //!< "t_end" / "landed" / "max_time"

}  // namespace throwkit
