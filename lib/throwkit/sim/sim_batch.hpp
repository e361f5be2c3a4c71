// Many throws, each possibly over several randomised trials (gripper timing jitter, release speed
// noise), simulated over threads: every (throw, trial) pair is one task with its own random stream
// (seeded from the seed, the throw and the trial), so results do not depend on the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "throwkit/robot/robot.hpp"
#include "throwkit/sim/throw_sim.hpp"
#include "throwkit/trajectory/trajectory_file.hpp"

namespace throwkit::sim {

//! How each throw is run.
struct BatchOptions {
  int trials = 1;              //!< trials per throw, >= 1
  double release_jitter = 0;   //!< standard deviation of the gripper command time [s], >= 0
  double speed_noise = 0;      //!< standard deviation of the relative release speed [-], >= 0
  uint64_t seed = 1;
  double release_delay = 0;    //!< the command goes this much before the trajectory's gripper time [s]
  double gripper_delay = 0;    //!< command -> fingers moving [s], >= 0
  double speed_scale = 1;      //!< every release speed times this [-], in [0.05, 1.5]
  int threads = 1;
  bool trace = false;          //!< keep every step's ball state
  std::size_t first_index = 0; //!< index of records[0] in its file (the `throw` column and the
                               //!< random streams, so that one throw alone gets its own trials)
};

//! Checks the options (ValueError: trials, release_jitter, speed_noise, release_delay,
//! gripper_delay, speed_scale).
void check_batch_options(const BatchOptions& o);

//! One simulated trial.
struct TrialResult {
  std::size_t index = 0;  //!< the throw's index in its file (BatchOptions::first_index + record)
  int trial = 0;
  Eigen::Vector3d target;
  TrialSettings settings;
  ThrowOutcome outcome;
};

//! The trial settings of (throw, trial) under `o` (deterministic in seed, throw and trial).
TrialSettings trial_settings(const BatchOptions& o, std::size_t index, int trial);

//! Simulates every record (targets[i] is record i's box) `o.trials` times; a record whose target
//! is not finite (its box could not be placed) is skipped and has no results. `done(n)` is called
//! after each finished task (from any thread). Results in (record, trial) order.
std::vector<TrialResult> run_batch(const SimModel& model, const RobotModel& robot,
                                   const std::vector<trajectory::TrajectoryRecord>& records,
                                   const std::vector<Eigen::Vector3d>& targets, const BatchOptions& o,
                                   const std::function<void(uint64_t)>& done = {});

//! Memory the results of run_batch need [bytes], before it allocates them: a row per (throw,
//! trial) and, with o.trace, every step of each run (at most the run's own bound, (t_end /
//! playback rate + |command shift| + gripper delay + StopRule::max_time) / timestep + 1 steps).
double batch_memory(const std::vector<trajectory::TrajectoryRecord>& records, const BatchOptions& o, double timestep);

//! Success statistics of a batch.
struct BatchSummary {
  long trials = 0, in_box = 0, crossed = 0;
  long upright = 0;   //!< trials whose bottle stands (ThrowOutcome::upright)
  long hit_arm = 0;   //!< trials whose object touched the arm again after the release
  long arm_contact = 0;  //!< trials whose arm touched the mount, the ground or the box
  long breached = 0;  //!< trials whose ball sank through a box slab (ThrowOutcome::breach)
  //! Landing error at the target height (a bottle: where it touches the ground) [m].
  double median_error = 0, p95_error = 0, max_error = 0;
  //! Per throw: share of its trials in the box, or for a bottle upright (NaN: not simulated).
  std::vector<double> rate;
};
//! `rate[i]` is record i's (index first_index + i).
BatchSummary summarize(const std::vector<TrialResult>& results, std::size_t throws, std::size_t first_index = 0);

}  // namespace throwkit::sim
