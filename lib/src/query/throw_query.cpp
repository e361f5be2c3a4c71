#include "throwkit/query/throw_query.hpp"

#include <algorithm>
#include <functional>
#include <cmath>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/query/throw_checker.hpp"
#include "throwkit/query/match_bounds.hpp"
#include "throwkit/query/throw_geometry.hpp"
#include "throwkit/robot/revolute_chain.hpp"

namespace throwkit::query {

const char* status_name(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::unreachable: return "unreachable";
    case Status::invalid: return "invalid";
    case Status::raw: return "raw";
  }
  return "?";
}

const char* select_name(Select s) {
  switch (s) {
    case Select::margin: return "margin";
    case Select::speed: return "speed";
    case Select::landing: return "landing";
  }
  return "?";
}

namespace {

constexpr double kAbsurd = 1000.0;       // [m]: a target farther than this is not a box position
constexpr int64_t kDefaultCandidates = 64;
constexpr size_t kEnoughSolved = 2;      // exact throws compared before the best is chosen
constexpr size_t kWaiting = 8;           // candidates gathered before the best-first search pops

struct Candidate {
  double raw;   // vmax - v
  int64_t slot, row;
  double v, dist;
  int32_t ip, ig;
};
struct WorseFirst {  // priority queue order: highest raw margin, then lowest slot, on top
  bool operator()(const Candidate& a, const Candidate& b) const {
    return a.raw != b.raw ? a.raw < b.raw : (a.slot != b.slot ? a.slot > b.slot : a.row > b.row);
  }
};

// Visiting order of (bound, cell): the highest bound first, then the lowest cell.
const auto kHigherBoundFirst = [](const std::pair<double, size_t>& a, const std::pair<double, size_t>& b) {
  return a.first != b.first ? a.first > b.first : a.second < b.second;
};

struct Cell {
  int64_t id, iz;
  double vmax;  // largest vmax of the cell's slots
  size_t yaws;  // its yaw rows' largest vmax are dir_vmax[yaws .. yaws + np)
  // The bound's squared prefilter in plan(), linear in the box height z_B: with k = (vmax -
  // margin)^2 / g and w the top of the cell's height window for a box at 0, k + dz = bound_c -
  // z_B and k^2 + 2 k dz = bound_a - bound_b z_B.
  double bound_a, bound_b, bound_c;
};

}  // namespace

struct ThrowQuery::Impl {
  QueryOptions opt;
  HedgehogView h;
  int n = 0;
  int64_t nd = 1, nz = 1, np = 1, ng = 1, K = 1;
  RevoluteChain chain;
  Eigen::Vector2d axis;
  flight::Model flight;
  BrtIndex index;
  ThrowSolver solver;
  ThrowChecker checker;
  ThrowLimits lim;
  std::vector<Cell> cells;
  std::vector<size_t> id_cells_;   // the cells of grid d id are [id_cells_[id], id_cells_[id + 1])
  std::vector<double> dir_vmax;  // per cell and yaw: the largest vmax over pitch and k
  std::vector<double> sin_phi, cos_phi;  // of the hedgehog's yaw axis
  std::vector<double> r_min_, dz_hi_;    // per-target scratch: shortest flight per d, drop per z
  std::vector<std::pair<double, size_t>> order_;  // per-target scratch of plan()
  std::vector<SlotQuery> qs_;
  std::vector<SlotMatch> matches_;  // per-target scratch of plan()
  std::vector<Candidate> heap_;     // per-target scratch of plan(): see push()
  std::vector<double> best_raw_;    // per-target scratch of plan(): the budget best raw margins (a min-heap)
  std::vector<QueryThrow> solved_;  // per-target scratch of plan()
  std::unique_ptr<double[]> cos_sin_;  // per configuration row; see config_cos_sin()
  std::vector<unsigned char> cos_sin_ready_;
  std::unique_ptr<double[]> hand_z_;   // per configuration row; see hand_z()
  std::vector<unsigned char> hand_z_ready_;
  std::vector<double> cos_lo_, sin_lo_, cos_hi_, sin_hi_;  // of each grid pitch -+ the solver's slack
  std::vector<PitchBand> pitch_bands_;  // per pitch cell: its BRT states' pitches
  bool palm_filter = false;  // skip slots whose velocity points into the palm (see into_palm)
  int64_t ip_straight = 0;               // yaw closest to 0: the shortest flight of a cell
  double vmax_all = 0;
  double d_min = INFINITY;  // smallest d of a non-empty cell [m]

  Impl(const HedgehogView& hv, const brt::BrtFile& brt, const RobotModel& robot, const ThrowLimits& limits,
       const QueryOptions& o)
      : opt(o),
        h(hv),
        n(robot.dof()),
        chain(RevoluteChain::from_kdl(robot.chain())),
        axis(chain.links()[0].t.head<2>()),
        flight{brt.gravity, brt.drag, flight::kDefaultTolerance},
        index(brt.states, brt.rows, hv.grid.z, hv.grid.gamma, o.brt_bin,
              hv.slots == 0 ? 0.0 : *std::max_element(hv.vmax, hv.vmax + hv.slots) - o.margin),
        solver(chain, limits, flight, axis),
        checker(robot, limits, flight),
        lim(limits) {
    const auto& g = h.grid;
    nd = g.nd(), nz = g.z.count, np = g.phi.count, ng = g.gamma.count, K = h.keep;
    for (int64_t ip = 0; ip < np; ++ip) {
      sin_phi.push_back(std::sin(g.phi.value(ip)));
      cos_phi.push_back(std::cos(g.phi.value(ip)));
      if (std::fabs(g.phi.value(ip)) < std::fabs(g.phi.value(ip_straight))) ip_straight = ip;
    }
    const double slack = pitch_slack();
    for (int64_t ig = 0; ig < ng; ++ig) {
      const double gam = g.gamma.value(ig);
      cos_lo_.push_back(std::cos(gam - slack)), sin_lo_.push_back(std::sin(gam - slack));
      cos_hi_.push_back(std::cos(gam + slack)), sin_hi_.push_back(std::sin(gam + slack));
    }
    palm_filter = g.kind == HedgehogKind::fixed && !o.raw && 2 * slack < M_PI;
    for (int64_t ig = 0; ig < ng; ++ig) {
      const auto [lo, hi] = index.pitch_range(ig);
      pitch_bands_.push_back(PitchBand::of(lo, hi));
    }
    for (int64_t id = 0; id < nd; ++id) {
      id_cells_.push_back(cells.size());
      for (int64_t iz = 0; iz < nz; ++iz) {
        double best = 0;
        for (int64_t k = slot(id, iz, 0, 0, 0); k < slot(id, iz, 0, 0, 0) + np * ng * K; ++k) best = std::max(best, h.vmax[k]);
        if (best > 0) {
          const double a = std::max(0.0, best - o.margin);
          const double k = a * a / flight.gravity, w = index.z_cell_window(iz, 0.0).second;
          cells.push_back({id, iz, best, dir_vmax.size(), k * k + 2 * k * w, 2 * k, k + w});
          for (int64_t ip = 0; ip < np; ++ip)
            dir_vmax.push_back(*std::max_element(h.vmax + slot(id, iz, ip, 0, 0), h.vmax + slot(id, iz, ip, 0, 0) + ng * K));
          if (g.kind == HedgehogKind::fixed) d_min = std::min(d_min, g.d.value(id));
        }
        vmax_all = std::max(vmax_all, best);
      }
    }
    id_cells_.push_back(cells.size());
  }

  int64_t slot(int64_t id, int64_t iz, int64_t ip, int64_t ig, int64_t k) const {
    return (((id * nz + iz) * np + ip) * ng + ig) * K + k;
  }
  const double* config(int64_t s) const { return &h.configs[static_cast<size_t>(h.config_row[s]) * n]; }
  // cos and sin of a slot's configuration, computed the first time a target needs them (at
  // load they would cost milliseconds; a batch meets the same configurations again and again).
  const double* config_cos_sin(int64_t s) {
    const size_t row = static_cast<size_t>(h.config_row[s]);
    if (!cos_sin_) {
      cos_sin_.reset(new double[static_cast<size_t>(h.configs_count) * 2 * n]);
      cos_sin_ready_.assign(static_cast<size_t>(h.configs_count), 0);
    }
    double* cs = &cos_sin_[row * 2 * n];
    if (!cos_sin_ready_[row]) {
      const double* q = &h.configs[row * n];
      for (int i = 0; i < n; ++i) cs[2 * i] = std::cos(q[i]), cs[2 * i + 1] = std::sin(q[i]);
      cos_sin_ready_[row] = 1;
    }
    return cs;
  }
  // How far the solver may move a slot's pitch (ThrowSolver::solve's pitch_slack).
  double pitch_slack() const { return 0.5 * h.grid.gamma.step; }
  // The hand's z axis of a slot's configuration in the frame of its tip's outward radial
  // direction (radial, tangential, up), computed the first time a target needs it. Turning
  // joint 1 (vertical) turns the hand and that frame together, so the angle between the hand's
  // z axis and a velocity of yaw phi and pitch gamma is the slot's own, whatever the box. Zero
  // when the tip is on joint 1's axis (no radial direction).
  const double* hand_z(int64_t s) {
    const size_t row = static_cast<size_t>(h.config_row[s]);
    if (!hand_z_) {
      hand_z_.reset(new double[static_cast<size_t>(h.configs_count) * 3]);
      hand_z_ready_.assign(static_cast<size_t>(h.configs_count), 0);
    }
    double* z = &hand_z_[row * 3];
    if (!hand_z_ready_[row]) {
      const Rigid pose = chain.pose(config(s));
      const Eigen::Vector2d rel = pose.t.head<2>() - axis;
      const double len = rel.norm();
      const Eigen::Vector3d hz = pose.R.col(2);
      if (len > 1e-9) {
        const Eigen::Vector2d er = rel / len;
        z[0] = hz.x() * er.x() + hz.y() * er.y(), z[1] = -hz.x() * er.y() + hz.y() * er.x(), z[2] = hz.z();
      } else {
        z[0] = z[1] = z[2] = 0;
      }
      hand_z_ready_[row] = 1;
    }
    return z;
  }
  // Whether slot s's throw points into the palm at every pitch the solver may try (the
  // slot's pitch within +-pitch_slack(), yaw phi exactly): the solver would drop it as `palm`.
  bool into_palm(int64_t s, int64_t ip, int64_t ig) {
    return query::into_palm(hand_z(s), cos_phi[ip], sin_phi[ip], cos_lo_[ig], sin_lo_[ig], cos_hi_[ig], sin_hi_[ig]);
  }
  Eigen::Vector3d tip(int64_t s) const {
    const double* t = &h.tip_pos[static_cast<size_t>(h.config_row[s]) * 3];
    return {t[0], t[1], t[2]};
  }
  // (ip, ig) of a slot.
  std::pair<int32_t, int32_t> direction(int64_t s) const {
    const int64_t d = (s / K) % (np * ng);
    return {static_cast<int32_t>(d / ng), static_cast<int32_t>(d % ng)};
  }

  // Queries of one cell for the expanded method (grid d, report §2.2). With `prefilter`
  // (z_B given), slots whose vmax cannot beat the lowest speed any matching state has are
  // left out: exact, the match result is the same.
  // With `palm_skipped`, slots into_palm() are left out too and counted there.
  void cell_queries(const Cell& c, double r_B, std::vector<SlotQuery>& out, const double* prefilter_zB = nullptr,
                    int64_t* palm_skipped = nullptr) {
    const double dz_hi = prefilter_zB ? index.z_cell_window(c.iz, *prefilter_zB).second : 0;
    const double d = h.grid.d.value(c.id);
    for (int64_t ip = 0; ip < np; ++ip) {
      const double r = flight_distance(r_B, d, sin_phi[ip], cos_phi[ip]);
      if (!std::isfinite(r)) continue;
      const double r_lo = std::max(0.0, r - opt.tol), r_hi = r + opt.tol;
      const double v_lb = prefilter_zB ? min_release_speed(flight.gravity, r_lo, dz_hi) : 0;
      // No slot of the yaw row passes when its fastest does not (x - margin is monotone in x).
      const double top = dir_vmax[c.yaws + ip] - opt.margin;
      if (!(top > 0 && top > v_lb)) continue;
      int64_t s = slot(c.id, c.iz, ip, 0, 0);
      for (int64_t ig = 0; ig < ng; ++ig) {
        for (int64_t k = 0; k < K; ++k, ++s) {
          const double vm = h.vmax[s], vb = vm - opt.margin;
          if (!(vm > 0 && vb > 0 && vb > v_lb) || h.config_row[s] < 0) continue;  // no configuration: nothing to throw with
          if (prefilter_zB && !may_be_slower(pitch_bands_[ig], vb, flight.gravity, r_lo, r_hi, dz_hi)) continue;
          if (palm_skipped && into_palm(s, ip, ig)) {
            ++*palm_skipped;
            continue;
          }
          // Fields written in place: a braced temporary is assembled on the stack by narrower
          // stores and copied by wider loads, which stall store forwarding (measured: the
          // hottest instructions of plan()).
          SlotQuery& q = out.emplace_back();
          q.slot = s, q.iz = c.iz, q.ig = ig, q.dist_lo = r - opt.tol, q.dist_hi = r + opt.tol, q.v_below = vb;
        }
      }
    }
  }

  // Shortest flight distance of any yaw from each grid d to a box at r_B (NaN: none). r(d, phi)
  // grows with |phi| (r_B - d <= sqrt(r_B^2 - d^2) for d <= r_B), so the yaw closest to 0 flies
  // shortest unless it has no r at all.
  void shortest_flights(double r_B, std::vector<double>& out) const {
    out.assign(static_cast<size_t>(nd), std::nan(""));
    for (int64_t id = 0; id < nd; ++id) {
      const double d = h.grid.d.value(id);
      double r = flight_distance(r_B, d, sin_phi[ip_straight], cos_phi[ip_straight]);
      if (!std::isfinite(r))
        for (int64_t ip = 0; ip < np; ++ip) {
          const double x = flight_distance(r_B, d, sin_phi[ip], cos_phi[ip]);
          if (std::isfinite(x) && !(x >= r)) r = x;
        }
      out[id] = r;
    }
  }

  // Queries over every slot of a mobile hedgehog (direct: only directions that point at the box).
  void mobile_queries(const Eigen::Vector3d& T, std::vector<SlotQuery>& out) const {
    for (int64_t iz = 0; iz < nz; ++iz)
      for (int64_t ip = 0; ip < np; ++ip)
        for (int64_t ig = 0; ig < ng; ++ig)
          for (int64_t k = 0; k < K; ++k) {
            const int64_t s = slot(0, iz, ip, ig, k);
            const double vb = h.vmax[s] - opt.margin;
            if (!(h.vmax[s] > 0 && vb > 0) || h.config_row[s] < 0) continue;
            if (opt.method == Method::mobile) {
              out.push_back({s, iz, ig, -INFINITY, INFINITY, vb});
              continue;
            }
            const Eigen::Vector3d p = tip(s);
            const Eigen::Vector2d w = T.head<2>() - p.head<2>();
            const double alpha = std::atan2(p.y() - axis.y(), p.x() - axis.x());
            const double phi = wrap_angle(std::atan2(w.y(), w.x()) - alpha);
            const auto [lo, hi] = bin_axis(h.grid.phi, phi, Binning::nearest, 0.0);
            if (lo > ip || ip > hi) continue;
            out.push_back({s, iz, ig, w.norm() - opt.tol, w.norm() + opt.tol, vb});
          }
  }

  // Candidates as a binary heap (std::push_heap order: best on top) in a vector kept across
  // targets, so that a target allocates nothing for it.
  void push(std::vector<Candidate>& heap, const std::vector<SlotMatch>& ms) const {
    for (const auto& m : ms) {
      const auto [ip, ig] = direction(m.slot);
      heap.push_back({h.vmax[m.slot] - m.v, m.slot, m.row, m.v, m.dist, ip, ig});
      std::push_heap(heap.begin(), heap.end(), WorseFirst());
    }
  }

  // Mobile: where the base must stand so the throw of slot s over distance r reaches T, the
  // closest such place to the origin (joint 1 turns the arm towards the box).
  Eigen::Vector2d base_for(int64_t s, double r, const Eigen::Vector3d& T, double phi) const {
    const Eigen::Vector3d p = tip(s);
    const Eigen::Vector2d rel = p.head<2>() - axis;
    const double alpha = std::atan2(rel.y(), rel.x());
    const Eigen::Vector2d er(std::cos(alpha), std::sin(alpha)), et(-er.y(), er.x());
    const double rho = (rel + r * (std::cos(phi) * er + std::sin(phi) * et)).norm();
    const Eigen::Vector2d ta = T.head<2>() - axis;
    const double len = ta.norm();
    const Eigen::Vector2d dir = len > 0 ? Eigen::Vector2d(ta / len) : Eigen::Vector2d::UnitX();
    return ta - rho * dir;
  }

  bool better(const QueryThrow& a, const QueryThrow& b) const {
    if (opt.method == Method::mobile && a.travel != b.travel) return a.travel < b.travel;
    switch (opt.select) {
      case Select::speed:
        if (a.peak_dq_ratio != b.peak_dq_ratio) return a.peak_dq_ratio < b.peak_dq_ratio;
        break;
      case Select::landing:
        if (a.landing_speed != b.landing_speed) return a.landing_speed < b.landing_speed;
        break;
      case Select::margin: break;
    }
    if (a.margin != b.margin) return a.margin > b.margin;
    return a.slot < b.slot;
  }

  QueryThrow raw_throw(const Candidate& c, const Eigen::Vector3d& T) {
    QueryThrow t;
    t.slot = c.slot, t.brt_row = c.row, t.raw_margin = c.raw, t.margin = c.raw;
    Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(config(c.slot), n);
    const double phi = h.grid.phi.value(c.ip), gam = h.grid.gamma.value(c.ig);
    if (opt.method == Method::expanded) {  // joint 1 from the grid's d, as the report's method
      const Eigen::Vector2d box = T.head<2>() - axis, rel = tip(c.slot).head<2>() - axis;
      const double d = h.grid.d.value(c.slot / (nz * np * ng * K));
      const double r = flight_distance(box.norm(), d, phi);
      q(0) += wrap_angle(tip_azimuth(std::atan2(box.y(), box.x()), d, phi, r) - std::atan2(rel.y(), rel.x()));
    }
    const Eigen::Vector3d p = chain.position(q.data());
    const double theta = std::atan2(p.y() - axis.y(), p.x() - axis.x()) + phi;
    t.q = q;
    t.release = p;
    t.velocity = c.v * Eigen::Vector3d(std::cos(gam) * std::cos(theta), std::cos(gam) * std::sin(theta), std::sin(gam));
    t.dq = Eigen::Map<const Eigen::VectorXd>(&h.dq_max[static_cast<size_t>(c.slot) * n], n) * (c.v / h.vmax[c.slot]);
    t.peak_dq_ratio = (t.dq.array().abs() / lim.dq_max.array()).maxCoeff();
    t.max_speed = h.vmax[c.slot];
    t.land_err = checker.landing_error(t, T);
    double v, tf, vl;
    Drop why;
    const Eigen::Vector2d w = T.head<2>() - p.head<2>();
    if (solver.release_speed(w.norm(), p.z() - T.z(), gam, &v, &tf, &vl, &why)) t.flight_time = tf, t.landing_speed = vl;
    return t;
  }

  std::string unreachable_reason(const TargetResult& res, double r_B, double z_B, bool any_bound) const {
    if (res.n_candidates == 0) {
      if (h.grid.kind == HedgehogKind::fixed && r_B < d_min) return "inside the arm's footprint (closer than any hedgehog cell)";
      if (!any_bound) {
        const double top = h.grid.z.value(nz - 1) + vmax_all * vmax_all / (2 * flight.gravity);
        if (z_B > top) return "too high: above " + format_double(top) + " m, the highest any release reaches";
        return "too far for vmax (no cell is fast enough)";
      }
      if (res.palm_skipped > 0)
        return "no BRT state matches a slot whose throw can leave the palm (" + std::to_string(res.palm_skipped) +
               " slots throw into it)";
      return "no BRT state matches (the BRT does not cover this distance and drop)";
    }
    std::string s = std::to_string(res.n_candidates) + " candidates, none feasible:";
    for (int d = 0; d < kDrops; ++d)
      if (res.drops[d]) s += " " + std::string(drop_name(static_cast<Drop>(d))) + "=" + std::to_string(res.drops[d]);
    if (res.palm_skipped > 0) s += " (and " + std::to_string(res.palm_skipped) + " slots throwing into the palm skipped)";
    return s;
  }

  TargetResult plan(const Eigen::Vector3d& T) {
    TargetResult res;
    res.target = T;
    if (!T.allFinite() || T.cwiseAbs().maxCoeff() > kAbsurd) {
      res.status = Status::invalid;
      res.reason = T.allFinite() ? "target farther than 1 km" : "target is not finite";
      return res;
    }
    const Eigen::Vector2d box = T.head<2>() - axis;
    const double r_B = box.norm(), z_B = T.z();
    solver.forget();  // each target's throws depend on it alone (batch order, shards)
    std::vector<Candidate>& heap = heap_;
    heap.clear();
    std::vector<std::pair<double, size_t>>& order = order_;  // (bound, cell) for the best-first search
    order.clear();
    size_t next = 0;
    bool any_bound = false;
    int64_t* palm_skipped = palm_filter ? &res.palm_skipped : nullptr;
    std::vector<SlotQuery>& qs = qs_;
    qs.clear();
    if (opt.method == Method::expanded) {
      // Upper bound of the raw margin of any match in a cell: its best vmax less the lowest
      // speed any state reaching its shortest distance and highest drop has.
      shortest_flights(r_B, r_min_);
      dz_hi_.resize(static_cast<size_t>(nz));
      for (int64_t iz = 0; iz < nz; ++iz) dz_hi_[iz] = index.z_cell_window(iz, z_B).second;
      for (int64_t id = 0; id < nd; ++id) {
        const double r = r_min_[id];
        if (!std::isfinite(r)) continue;
        // vmax - min_release_speed(r', dz) > margin <=> r'^2 < k^2 + 2 k dz with k = (vmax -
        // margin)^2 / g (squaring v^2 = g (hypot(r', dz) - dz)): most cells fail it, without a
        // square root; both sides are linear in z_B (Cell::bound_a, _b, _c). Widened by 1e-9 so
        // that rounding never drops a cell the exact test below keeps.
        const double rr = std::max(0.0, r - opt.tol), rr2 = rr * rr;
        for (size_t c = id_cells_[id]; c < id_cells_[id + 1]; ++c) {
          const Cell& q = cells[c];
          if (!(q.bound_c > z_B) || !(rr2 <= (q.bound_a - q.bound_b * z_B) * (1 + 1e-9) + 1e-12)) continue;
          const double b = q.vmax - min_release_speed(flight.gravity, rr, dz_hi_[q.iz]);
          if (!(b > opt.margin)) continue;
          auto& e = order.emplace_back();  // in place, as in cell_queries
          e.first = b, e.second = c;
        }
      }
      any_bound = !order.empty();
      // --all visits every cell: sort once. Otherwise a target visits a few of hundreds:
      // pick each by a linear scan (cheaper than building a heap of them all).
      if (opt.all) std::sort(order.begin(), order.end(), kHigherBoundFirst);
      if (opt.matcher != Matcher::indexed) {  // the report's matchers see every cell at once
        for (auto& [b, c] : order) cell_queries(cells[c], r_B, qs, nullptr, palm_skipped);
        push(heap, match(opt.matcher, index, z_B, qs));
        next = order.size();
      }
    } else {
      mobile_queries(T, qs);
      any_bound = !qs.empty();
      push(heap, match(opt.matcher, index, z_B, qs));
    }
    res.n_candidates = static_cast<int64_t>(heap.size());
    const int64_t budget = opt.max_candidates > 0 ? opt.max_candidates : (opt.all ? INT64_MAX : kDefaultCandidates);
    // With all and a budget only the budget best candidates by raw margin are ever popped: once
    // that many are waiting and the next cell's bound is below the budget-th best of them, no
    // later cell (bounds fall along `order`) can hold one of them, so matching stops there with
    // the same candidates.
    std::vector<double>& best_raw = best_raw_;
    best_raw.clear();
    const bool stop_early = opt.all && budget < INT64_MAX && opt.matcher == Matcher::indexed;
    const auto keep_best_raw = [&](double raw) {
      if (static_cast<int64_t>(best_raw.size()) < budget) {
        best_raw.push_back(raw);
        std::push_heap(best_raw.begin(), best_raw.end(), std::greater<double>());
      } else if (raw > best_raw.front()) {
        std::pop_heap(best_raw.begin(), best_raw.end(), std::greater<double>());
        best_raw.back() = raw;
        std::push_heap(best_raw.begin(), best_raw.end(), std::greater<double>());
      }
    };
    if (stop_early)
      for (const Candidate& c : heap) keep_best_raw(c.raw);
    // Best-first by cell bound: cells are matched in the order of the best raw margin they could
    // hold until kWaiting candidates wait (every cell with all), then only when none is left.
    auto next_candidate = [&](Candidate& out) {
      while (next < order.size() && (opt.all || heap.size() < kWaiting)) {
        if (stop_early && static_cast<int64_t>(best_raw.size()) >= budget &&
            order[next].first + 1e-9 * (1 + std::abs(order[next].first)) < best_raw.front())
          break;
        if (!opt.all) {
          size_t best = next;
          for (size_t k = next + 1; k < order.size(); ++k)
            if (kHigherBoundFirst(order[k], order[best])) best = k;
          std::swap(order[next], order[best]);
        }
        qs.clear();
        cell_queries(cells[order[next++].second], r_B, qs, &z_B, palm_skipped);
        match_best(index, z_B, qs, matches_);
        res.n_candidates += static_cast<int64_t>(matches_.size());
        push(heap, matches_);
        if (stop_early)
          for (const SlotMatch& m : matches_) keep_best_raw(h.vmax[m.slot] - m.v);
      }
      if (heap.empty()) return false;
      std::pop_heap(heap.begin(), heap.end(), WorseFirst());
      out = heap.back();
      heap.pop_back();
      return true;
    };

    std::vector<QueryThrow>& solved = solved_;
    solved.clear();
    Candidate c;
    while (res.tried < budget && (opt.all || solved.size() < kEnoughSolved) && next_candidate(c)) {
      ++res.tried;
      if (opt.raw) {
        solved.push_back(raw_throw(c, T));
        if (!opt.all) break;
        continue;
      }
      QueryThrow t;
      t.slot = c.slot, t.brt_row = c.row, t.raw_margin = c.raw;
      Eigen::Vector3d local = T;
      if (opt.method == Method::mobile) {
        t.base = base_for(c.slot, c.dist, T, h.grid.phi.value(c.ip));
        t.travel = t.base.norm();
        local.head<2>() -= t.base;
      }
      Drop why;
      const Aim aim = opt.method == Method::direct ? Aim::as_is : Aim::turn_joint1;
      const query::ConfigFacts known{tip(c.slot), config_cos_sin(c.slot)};
      if (!solver.solve(config(c.slot), local, h.grid.phi.value(c.ip), h.grid.gamma.value(c.ig), aim,
                        pitch_slack(), t, &why, &known, opt.select == Select::speed)) {
        ++res.drops[static_cast<int>(why)];
        continue;
      }
      solved.push_back(std::move(t));
    }
    if (opt.raw) {
      res.status = solved.empty() ? Status::unreachable : Status::raw;
      res.throws = std::move(solved);
      if (res.throws.empty()) res.reason = unreachable_reason(res, r_B, z_B, any_bound);
      return res;
    }
    std::sort(solved.begin(), solved.end(), [&](const QueryThrow& a, const QueryThrow& b) { return better(a, b); });
    for (auto& t : solved) {
      // Only --select speed ranks by the peak ratio: the others finish the joint velocity of
      // the throws they keep, in order, here (ThrowSolver::solve, lowest_peak).
      if (!solver.lower_peak(t)) {
        ++res.drops[static_cast<int>(Drop::rotation_speed)];
        continue;
      }
      Eigen::Vector3d local = T;
      local.head<2>() -= t.base;
      std::string broken;
      t.land_err = checker.landing_error(t, local, &broken);
      if (!broken.empty() || !(t.land_err <= opt.land_tol)) {
        ++res.drops[static_cast<int>(Drop::verification)];
        continue;
      }
      t.release.head<2>() += t.base;
      res.throws.push_back(std::move(t));
      if (!opt.all) break;
    }
    res.status = res.throws.empty() ? Status::unreachable : Status::ok;
    if (res.throws.empty()) res.reason = unreachable_reason(res, r_B, z_B, any_bound);
    return res;
  }

  std::vector<SlotMatch> match_all(const Eigen::Vector3d& T) {
    std::vector<SlotQuery> qs;
    if (opt.method == Method::expanded) {
      const Eigen::Vector2d box = T.head<2>() - axis;
      for (const auto& c : cells) cell_queries(c, box.norm(), qs);
    } else {
      mobile_queries(T, qs);
    }
    return match(opt.matcher, index, T.z(), qs);
  }
};

ThrowQuery::ThrowQuery(const HedgehogView& hv, const brt::BrtFile& brt, const RobotModel& robot,
                       const ThrowLimits& limits, const QueryOptions& o) {
  const bool fixed = hv.grid.kind == HedgehogKind::fixed;
  if ((o.method == Method::expanded) != fixed)
    throw input_error(std::string("the hedgehog is of kind ") + kind_name(hv.grid.kind) + ", method " +
                      (o.method == Method::expanded ? "expanded needs a fixed" : o.method == Method::direct ? "direct needs a mobile" : "mobile needs a mobile") +
                      " hedgehog");
  if (hv.dof != robot.dof())
    throw input_error("the hedgehog has " + std::to_string(hv.dof) + " joints, the robot " + std::to_string(robot.dof()));
  if (!(o.tol > 0) || !std::isfinite(o.tol))
    throw ValueError("tol", "distance window tol must be > 0 [m], got " + format_double(o.tol));
  if (!(o.margin >= 0) || !std::isfinite(o.margin))
    throw ValueError("margin", "speed margin must be >= 0 [m/s], got " + format_double(o.margin));
  if (!(o.land_tol > 0)) throw ValueError("land_tol", "landing tolerance must be > 0 [m], got " + format_double(o.land_tol));
  // Checked for either rule (a tolerance given with the nearest rule is still a tolerance).
  if (!(o.brt_bin.z_tol > 0) || !std::isfinite(o.brt_bin.z_tol))
    throw ValueError("z_tol", "BRT height tolerance must be > 0 [m], got " + format_double(o.brt_bin.z_tol));
  if (!(o.brt_bin.gamma_tol > 0) || !std::isfinite(o.brt_bin.gamma_tol))
    throw ValueError("gamma_tol", "BRT pitch tolerance must be > 0 [rad], got " + format_double(o.brt_bin.gamma_tol));
  if (o.raw && o.method == Method::mobile) throw usage_error("raw answers exist for the expanded and direct methods only");
  if (fixed && !RevoluteChain::from_kdl(robot.chain()).links().empty()) {
    Eigen::Vector3d p, dir;
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(robot.dof());
    RevoluteChain::from_kdl(robot.chain()).joint_axis(q0.data(), 0, p, dir);
    if (std::fabs(dir.z()) < 1 - 1e-9) throw input_error("the robot's first joint is not vertical: the fixed-base method needs it");
  }
  impl_ = std::make_unique<Impl>(hv, brt, robot, limits, o);
  // The BRT's speeds must reach below the hedgehog's: otherwise nothing can ever match. The
  // index keeps only states slower than the fastest slot less the margin.
  bool any = false;
  for (int64_t g = 0; g < hv.grid.gamma.count && !any; ++g) any = !impl_->index.states(g).empty();
  if (!any) {
    const auto& ga = hv.grid.gamma;
    throw input_error("no BRT state with a pitch in the hedgehog's " + format_double(ga.value(0) * 180 / M_PI) + ".." +
                      format_double(ga.value(ga.count - 1) * 180 / M_PI) + " deg is slower than its fastest slot, " +
                      format_double(impl_->vmax_all) + " m/s, less the margin " + format_double(o.margin) +
                      " m/s: the two files cannot match");
  }
}
ThrowQuery::~ThrowQuery() = default;
ThrowQuery::ThrowQuery(ThrowQuery&&) noexcept = default;

TargetResult ThrowQuery::plan(const Eigen::Vector3d& target) { return impl_->plan(target); }
std::vector<SlotMatch> ThrowQuery::match_all(const Eigen::Vector3d& target) { return impl_->match_all(target); }
const QueryOptions& ThrowQuery::options() const { return impl_->opt; }
int ThrowQuery::dof() const { return impl_->n; }

}  // namespace throwkit::query
