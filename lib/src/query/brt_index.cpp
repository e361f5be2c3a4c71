#include "throwkit/query/brt_index.hpp"

#include <algorithm>
#include <cmath>

#include "throwkit/brt/brt.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/value_error.hpp"

namespace throwkit::query {

namespace {
constexpr int64_t kMaxBuckets = 1 << 20;
}  // namespace

BrtIndex::BrtIndex(const double* states, int64_t rows, const GridAxis& z, const GridAxis& gamma,
                   const BrtBinning& binning, double v_limit, double bucket)
    : z_(z), gamma_(gamma), bin_(binning), rows_(rows) {
  if (!(bucket >= 0)) throw ValueError("dz_bucket", "dz bucket width must be >= 0 [m], got " + format_double(bucket));
  w_ = bucket > 0 ? bucket : (z.count > 1 && z.step > 0 ? z.step : 0.05);
  states_.assign(static_cast<size_t>(gamma.count), {});
  pitch_range_.assign(static_cast<size_t>(gamma.count), {INFINITY, -INFINITY});
  // Pitch cells are only reachable for slopes v_z / v_r inside the axis widened by its binning;
  // the slope test (v_r > 0 in every BRT state) skips atan2 for the many states outside.
  const double reach = (bin_.rule == Binning::nearest && gamma.count > 1 && gamma.step > 0 ? 0.5 * gamma.step : bin_.gamma_tol) + 1e-9;
  const double p_lo = std::max(gamma.value(0) - reach, -M_PI / 2), p_hi = std::min(gamma.value(gamma.count - 1) + reach, M_PI / 2);
  const double s_lo = p_lo <= -M_PI / 2 ? -INFINITY : std::tan(p_lo), s_hi = p_hi >= M_PI / 2 ? INFINITY : std::tan(p_hi);
  double lo = INFINITY, hi = -INFINITY;
  for (int64_t r = 0; r < rows; ++r) {
    const double* s = states + r * brt::kColumns;
    const double vr = s[brt::kVr], vz = s[brt::kVz];
    if (!(vr * vr + vz * vz < v_limit * v_limit)) continue;  // first: on capped data most are too fast
    if (vr > 0 && (vz < s_lo * vr || vz > s_hi * vr)) continue;
    const double pitch = std::atan2(vz, vr);
    const auto [g0, g1] = bin_axis(gamma, pitch, bin_.rule, bin_.gamma_tol);
    if (g0 > g1) continue;
    const BrtEntry e{s[brt::kDist], s[brt::kDz], std::sqrt(vr * vr + vz * vz), r};
    if (!std::isfinite(e.dist) || !std::isfinite(e.dz) || !std::isfinite(e.v)) continue;
    for (int64_t g = g0; g <= g1; ++g) {
      states_[g].push_back(e);
      pitch_range_[g] = {std::min(pitch_range_[g].first, pitch), std::max(pitch_range_[g].second, pitch)};
    }
    lo = std::min(lo, e.dz);
    hi = std::max(hi, e.dz);
  }
  if (!(lo <= hi)) lo = hi = 0;
  dz0_ = lo;
  nb_ = std::min<int64_t>(kMaxBuckets, static_cast<int64_t>(std::floor((hi - lo) / w_)) + 1);
  if (nb_ == kMaxBuckets) w_ = (hi - lo) / static_cast<double>(kMaxBuckets - 1) * (1 + 1e-12);
  by_dist_.resize(states_.size());
  offset_.resize(states_.size());
  min_v_.resize(states_.size());
  for (size_t g = 0; g < states_.size(); ++g) {
    auto& v = states_[g];
    // Counting sort into buckets, then each bucket by distance.
    auto& off = offset_[g];
    off.assign(static_cast<size_t>(nb_) + 1, 0);
    for (const auto& e : v) ++off[bucket_of(e.dz) + 1];
    for (int64_t b = 0; b < nb_; ++b) off[b + 1] += off[b];
    auto& d = by_dist_[g];
    d.resize(v.size());
    std::vector<int64_t> fill(off.begin(), off.end() - 1);
    for (const auto& e : v) d[fill[bucket_of(e.dz)]++] = e;
    auto& mv = min_v_[g];
    mv.assign(static_cast<size_t>(nb_), INFINITY);
    for (int64_t b = 0; b < nb_; ++b) {
      std::sort(d.begin() + off[b], d.begin() + off[b + 1], [](const BrtEntry& a, const BrtEntry& c) {
        return a.dist != c.dist ? a.dist < c.dist : a.row < c.row;
      });
      for (int64_t k = off[b]; k < off[b + 1]; ++k) mv[b] = std::min(mv[b], d[k].v);
    }
  }
}

int64_t BrtIndex::bucket_of(double dz) const {
  const double f = std::floor((dz - dz0_) / w_);
  if (!(f > 0)) return 0;
  return f >= static_cast<double>(nb_ - 1) ? nb_ - 1 : static_cast<int64_t>(f);
}

bool BrtIndex::in_z_cell(double dz, int64_t i, double z_B) const {
  const auto [lo, hi] = bin_axis(z_, z_B + dz, bin_.rule, bin_.z_tol);
  return lo <= i && i <= hi;
}

std::pair<double, double> BrtIndex::z_cell_window(int64_t i, double z_B) const {
  const bool nearest = bin_.rule == Binning::nearest && z_.count > 1 && z_.step > 0;
  const double half = nearest ? 0.5 * z_.step : bin_.z_tol;
  const double c = z_.value(i) - z_B;
  return {c - half - BrtIndex::kWindowSlack, c + half + BrtIndex::kWindowSlack};
}

}  // namespace throwkit::query
