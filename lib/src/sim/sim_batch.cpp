#include "throwkit/sim/sim_batch.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "throwkit/core/format.hpp"
#include "throwkit/core/thread_pool.hpp"
#include "throwkit/core/value_error.hpp"

namespace throwkit::sim {

namespace {

uint64_t mix(uint64_t x) {  // splitmix64 finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::min(p * static_cast<double>(v.size() - 1) + 0.5,
                                                   static_cast<double>(v.size() - 1)));
  return v[i];
}

}  // namespace

void check_batch_options(const BatchOptions& o) {
  if (o.trials < 1) throw ValueError("trials", "trials must be >= 1, got " + std::to_string(o.trials));
  const auto bad = [](double v) { return !std::isfinite(v) || v < 0; };
  if (bad(o.release_jitter) || o.release_jitter > 1)
    throw ValueError("release_jitter", "release timing jitter must be in [0, 1] [s], got " + format_double(o.release_jitter));
  if (bad(o.speed_noise) || o.speed_noise > 0.5)
    throw ValueError("speed_noise", "relative speed noise must be in [0, 0.5], got " + format_double(o.speed_noise));
  if (!std::isfinite(o.release_delay) || std::abs(o.release_delay) > 1)
    throw ValueError("release_delay", "release delay must be in [-1, 1] [s], got " + format_double(o.release_delay));
  if (bad(o.gripper_delay) || o.gripper_delay > 1)
    throw ValueError("gripper_delay", "gripper delay must be in [0, 1] [s], got " + format_double(o.gripper_delay));
  // a slower playback stretches the simulated time by 1 / speed_scale: 20 times at most
  if (!(o.speed_scale >= 0.05 && o.speed_scale <= 1.5))
    throw ValueError("speed_scale", "playback rate must be in [0.05, 1.5] [times the planned speed], got " +
                                        format_double(o.speed_scale));
}

TrialSettings trial_settings(const BatchOptions& o, std::size_t index, int trial) {
  TrialSettings s;
  s.command_shift = -o.release_delay;
  s.gripper_delay = o.gripper_delay;
  s.speed_scale = o.speed_scale;
  if (o.release_jitter > 0 || o.speed_noise > 0) {
    std::mt19937_64 rng(mix(mix(o.seed) ^ mix(static_cast<uint64_t>(index) * 0x100000001b3ULL + static_cast<uint64_t>(trial))));
    std::normal_distribution<double> normal(0, 1);
    const double a = normal(rng), b = normal(rng);
    s.command_shift += o.release_jitter * a;
    s.speed_scale *= std::max(1 + o.speed_noise * b, 0.01);
  }
  return s;
}

double batch_memory(const std::vector<trajectory::TrajectoryRecord>& records, const BatchOptions& o, double timestep) {
  const double trials = static_cast<double>(o.trials);
  double bytes = static_cast<double>(records.size()) * trials * static_cast<double>(sizeof(TrialResult));
  if (o.trace) {
    // a noisy playback rate can be slower than speed_scale: 5 standard deviations of it
    const double rate = std::max(1e-3, o.speed_scale * (1 - 5 * o.speed_noise));
    const double shift = std::abs(o.release_delay) + 5 * o.release_jitter + o.gripper_delay + StopRule{}.max_time;
    for (const trajectory::TrajectoryRecord& r : records)
      bytes += trials * ((r.tr.t_end / rate + shift) / timestep + 1) * static_cast<double>(sizeof(TracePoint));
  }
  return bytes;
}

std::vector<TrialResult> run_batch(const SimModel& model, const RobotModel& robot,
                                   const std::vector<trajectory::TrajectoryRecord>& records,
                                   const std::vector<Eigen::Vector3d>& targets, const BatchOptions& o,
                                   const std::function<void(uint64_t)>& done) {
  std::vector<std::size_t> kept;  // the records to simulate (a skipped one has a non-finite target)
  for (std::size_t k = 0; k < records.size(); ++k)
    if (targets[k].allFinite()) kept.push_back(k);
  const int64_t n = static_cast<int64_t>(kept.size()) * o.trials;
  std::vector<TrialResult> out(static_cast<std::size_t>(n));
  const int threads = std::max(1, static_cast<int>(std::min<int64_t>(thread_count(o.threads), std::max<int64_t>(n, 1))));
  std::vector<std::unique_ptr<ThrowSimulator>> sims(static_cast<std::size_t>(threads));
  parallel_for(n, threads, [&](int64_t task, int worker) {
    auto& sim = sims[static_cast<std::size_t>(worker)];
    if (!sim) sim = std::make_unique<ThrowSimulator>(model, robot);
    const std::size_t k = kept[static_cast<std::size_t>(task / o.trials)];
    const int trial = static_cast<int>(task % o.trials);
    const trajectory::TrajectoryRecord& r = records[k];
    TrialResult& res = out[static_cast<std::size_t>(task)];
    res.index = o.first_index + k;
    res.trial = trial;
    res.target = targets[k];
    res.settings = trial_settings(o, res.index, trial);
    res.outcome = sim->run(r.tr, r.q_r, r.dq_r, res.target, res.settings, o.trace);
    if (done) done(1);
  });
  return out;
}

BatchSummary summarize(const std::vector<TrialResult>& results, std::size_t throws, std::size_t first_index) {
  BatchSummary s;
  std::vector<double> errors;
  std::vector<long> per(throws, 0), in(throws, 0);
  for (const TrialResult& r : results) {
    const std::size_t k = r.index - first_index;
    ++s.trials;
    ++per[k];
    if (r.outcome.in_box) ++s.in_box;
    if (r.outcome.upright) ++s.upright;
    if (r.outcome.in_box || r.outcome.upright) ++in[k];
    if (r.outcome.breach) ++s.breached;
    if (r.outcome.hit_arm) ++s.hit_arm;
    if (r.outcome.arm_contact) ++s.arm_contact;
    if (r.outcome.crossed) {
      ++s.crossed;
      errors.push_back(r.outcome.land_error);
    }
  }
  s.median_error = quantile(errors, 0.5);
  s.p95_error = quantile(errors, 0.95);
  s.max_error = errors.empty() ? std::nan("") : *std::max_element(errors.begin(), errors.end());
  for (std::size_t i = 0; i < throws; ++i)
    s.rate.push_back(per[i] ? static_cast<double>(in[i]) / static_cast<double>(per[i]) : std::nan(""));
  return s;
}

}  // namespace throwkit::sim
