// The online step (report ch. 2-3): for a box position, match the hedgehog with the BRT, turn
// the best candidates into exact throws (ThrowSolver) and return those that an independent
// re-flight (ThrowChecker) lands on the box. Methods: expanded (fixed-base hedgehog, §2.2),
// direct (mobile hedgehog, only throws that need no motion of joint 1 or the base, §2.1),
// mobile (mobile hedgehog, Alg. 2: the base moves; its position is returned). See docs/query.md.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/brt/brt_file.hpp"
#include "throwkit/hedgehog/hedgehog_file.hpp"
#include "throwkit/query/brt_index.hpp"
#include "throwkit/query/match.hpp"
#include "throwkit/query/throw_solver.hpp"
#include "throwkit/robot/robot.hpp"

namespace throwkit::query {

enum class Method { expanded, direct, mobile };
//! margin: largest max_speed - speed; speed: lowest peak |dq_i|/dq_max_i; landing: lowest landing speed.
enum class Select { margin, speed, landing };
//! "margin", "speed", "landing".
const char* select_name(Select s);
//! ok: at least one verified throw; unreachable: none; invalid: the target itself is unusable;
//! raw: the unrefined grid answers (QueryOptions::raw).
enum class Status { ok, unreachable, invalid, raw };
const char* status_name(Status s);

//! Every option of a query.
struct QueryOptions {
  Method method = Method::expanded;
  Matcher matcher = Matcher::indexed;
  BrtBinning brt_bin;           //!< how BRT states fall into (z, gamma) cells
  double tol = 0.05;            //!< distance window half-width of the match [m], > 0
  double margin = 0.1;          //!< a state matches when its speed < vmax - margin [m/s], >= 0
  Select select = Select::margin;
  bool all = false;             //!< every verified throw, not only the best
  int64_t max_candidates = 0;   //!< candidates turned into throws per target; 0: 64 (every one with all)
  bool raw = false;             //!< return the unrefined grid answers instead of exact throws
  double land_tol = 1e-3;       //!< a verified throw lands within this of the box [m]
};

//! A throw with where it came from.
struct QueryThrow : Throw {
  int64_t slot = -1;        //!< hedgehog slot
  int64_t brt_row = -1;     //!< matched BRT state
  double raw_margin = 0;    //!< vmax(slot) - speed of the BRT state [m/s]
  Eigen::Vector2d base = Eigen::Vector2d::Zero();  //!< base position (mobile) [m]
  double travel = 0;        //!< base travel from the origin (mobile) [m]
  Eigen::VectorXd ddq;      //!< release joint acceleration [rad/s^2]: throw-plan's; empty (zero) from the query
};

//! The answer for one target.
struct TargetResult {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Status status = Status::unreachable;
  int64_t n_candidates = 0;       //!< matched slots examined before the search stopped
  int64_t tried = 0;              //!< candidates turned into throws
  std::vector<QueryThrow> throws; //!< best first (one unless QueryOptions::all)
  std::array<int64_t, kDrops> drops{};  //!< candidates dropped, by reason
  int64_t palm_skipped = 0;       //!< slots of the visited cells left out before matching: every throw they allow points into the palm
  std::string reason;             //!< why unreachable or invalid
};

//! The query engine: holds the hedgehog, the BRT index and the solvers. One object per thread.
class ThrowQuery {
 public:
  //! Validates that the files fit together and the method (input_error naming both values
  //! otherwise: wrong hedgehog kind for the method, BRT speeds that cannot match the hedgehog's,
  //! joints that differ) and the options (usage_error).
  //! `hedgehog` (e.g. map_hedgehog's view) and `brt` must outlive the object.
  ThrowQuery(const HedgehogView& hedgehog, const brt::BrtFile& brt, const RobotModel& robot,
             const ThrowLimits& limits, const QueryOptions& options);
  ~ThrowQuery();
  ThrowQuery(ThrowQuery&&) noexcept;

  //! Plans throws into a box at `target` (base frame [m]). Non-finite or absurd targets
  //! (beyond 1 km) give status invalid.
  TargetResult plan(const Eigen::Vector3d& target);

  //! The match step alone for `target` (every cell, no pruning): one SlotMatch per matched slot.
  std::vector<SlotMatch> match_all(const Eigen::Vector3d& target);

  const QueryOptions& options() const;
  int dof() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace throwkit::query
