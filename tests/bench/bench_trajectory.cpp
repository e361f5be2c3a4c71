// Time per planned throw (approach + braking) on the Panda from the ready pose: joint limits only
// (closed-form pieces, analytic extrema), and with every Cartesian limit (the proof between nodes plus
// the time-scaling search where a limit binds). Release states drawn once (fixed seed), kept when
// feasible, and cycled. The counter median_us is the median wall time of one throw.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "throwkit/core/error.hpp"
#include "throwkit/robot/revolute_chain.hpp"
#include "throwkit/robot/robot.hpp"
#include "throwkit/trajectory/throw_trajectory.hpp"

namespace {

namespace tj = throwkit::trajectory;

struct Setup {
  throwkit::RobotSetup rs = throwkit::load_robot_with_profile("", "", "", "");
  throwkit::RevoluteChain chain = throwkit::RevoluteChain::from_kdl(rs.robot.chain());
  tj::ArmLimits lim = tj::ArmLimits::from(rs.robot, rs.profile);
  Eigen::VectorXd start = (Eigen::VectorXd(7) << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4).finished();
};
const Setup& setup() {
  static const Setup s;
  return s;
}

struct Release {
  Eigen::VectorXd q, dq;
};
// Feasible release states for the planner (both variants), within 10 % of the position limits
// and 35 % of the velocity limits.
const std::vector<Release>& releases() {
  static const std::vector<Release> out = [] {
    const Setup& s = setup();
    const tj::Planner all(s.chain, s.lim, tj::PlanOptions{});
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<Release> r;
    while (r.size() < 256) {
      Release x{Eigen::VectorXd(7), Eigen::VectorXd(7)};
      for (int i = 0; i < 7; ++i) {
        x.q[i] = s.lim.q_min[i] + (s.lim.q_max[i] - s.lim.q_min[i]) * (0.1 + 0.8 * U(rng));
        x.dq[i] = s.lim.dq_max[i] * 0.35 * (2 * U(rng) - 1);
      }
      try {
        all.plan(s.start, x.q, x.dq);
        r.push_back(x);
      } catch (const throwkit::Error&) {
      }
    }
    return r;
  }();
  return out;
}

void run(benchmark::State& state, bool cartesian) {
  const Setup& s = setup();
  tj::PlanOptions o;
  o.cartesian = cartesian;
  o.report_peaks = false;  // the joint-only stage: no Cartesian sampling at all
  o.time_grid = 1e-3;
  const tj::Planner planner(s.chain, s.lim, o);
  const auto& rs = releases();
  std::size_t i = 0;
  std::vector<double> us;  // wall time of each throw [us], for the median
  us.reserve(1 << 16);
  for (auto _ : state) {
    const Release& r = rs[i++ % rs.size()];
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(planner.plan(s.start, r.q, r.dq));
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  state.SetItemsProcessed(state.iterations());
  std::sort(us.begin(), us.end());
  if (!us.empty()) state.counters["median_us"] = us[us.size() / 2];
}

void BM_PlanJointLimits(benchmark::State& state) { run(state, false); }
void BM_PlanAllLimits(benchmark::State& state) { run(state, true); }

}  // namespace

BENCHMARK(BM_PlanJointLimits)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlanAllLimits)->Unit(benchmark::kMicrosecond);
