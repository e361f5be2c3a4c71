#include "throwkit/query/match.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <tuple>

namespace throwkit::query {

const char* matcher_name(Matcher m) {
  switch (m) {
    case Matcher::iterative: return "iterative";
    case Matcher::sorted: return "sorted";
    case Matcher::vectorized: return "vectorized";
    case Matcher::indexed: return "indexed";
  }
  return "?";
}

namespace {

using Group = std::vector<BrtEntry>;

// Lowest (v, row) wins.
inline void consider(SlotMatch& m, const BrtEntry& e) {
  ++m.pairs;
  if (m.row < 0 || e.v < m.v || (e.v == m.v && e.row < m.row)) {
    m.row = e.row;
    m.v = e.v;
    m.dist = e.dist;
  }
}

inline bool matches(const SlotQuery& q, const BrtEntry& e) {
  return e.dist > q.dist_lo && e.dist < q.dist_hi && e.v < q.v_below;
}

// The report's GroupBy for one target: the states of every (z, gamma) cell used by a query,
// found by testing every state of the pitch cell against the height cell (no index).
std::map<std::pair<int64_t, int64_t>, Group> group_by_scan(const BrtIndex& index, double z_B,
                                                          const std::vector<SlotQuery>& queries) {
  std::map<std::pair<int64_t, int64_t>, Group> groups;
  for (const auto& q : queries) groups[{q.iz, q.ig}];
  for (auto& [key, group] : groups)
    for (const auto& e : index.states(key.second))
      if (index.in_z_cell(e.dz, key.first, z_B)) group.push_back(e);
  return groups;
}

std::vector<SlotMatch> finish(const std::vector<SlotQuery>& queries, std::vector<SlotMatch>& all) {
  std::vector<SlotMatch> out;
  for (size_t k = 0; k < queries.size(); ++k)
    if (all[k].row >= 0) out.push_back(all[k]);
  return out;
}

// Report Alg. 4: for every slot, every state of its cell.
std::vector<SlotMatch> match_iterative(const BrtIndex& index, double z_B, const std::vector<SlotQuery>& queries) {
  auto groups = group_by_scan(index, z_B, queries);
  std::vector<SlotMatch> all(queries.size());
  for (size_t k = 0; k < queries.size(); ++k) {
    const SlotQuery& q = queries[k];
    all[k].slot = q.slot;
    for (const auto& e : groups[{q.iz, q.ig}])
      if (matches(q, e)) consider(all[k], e);
  }
  return finish(queries, all);
}

// Report Alg. 5: states of a cell sorted by speed, slots by threshold; the states slower than
// a threshold are a prefix, found by bisection and only extended for the next threshold.
std::vector<SlotMatch> match_sorted(const BrtIndex& index, double z_B, const std::vector<SlotQuery>& queries) {
  auto groups = group_by_scan(index, z_B, queries);
  std::map<std::pair<int64_t, int64_t>, std::vector<size_t>> slots_of;
  for (size_t k = 0; k < queries.size(); ++k) slots_of[{queries[k].iz, queries[k].ig}].push_back(k);
  std::vector<SlotMatch> all(queries.size());
  for (auto& [key, ks] : slots_of) {
    Group& g = groups[key];
    std::sort(g.begin(), g.end(), [](const BrtEntry& a, const BrtEntry& b) { return a.v != b.v ? a.v < b.v : a.row < b.row; });
    std::sort(ks.begin(), ks.end(), [&](size_t a, size_t b) { return queries[a].v_below < queries[b].v_below; });
    for (size_t k : ks) {
      const SlotQuery& q = queries[k];
      all[k].slot = q.slot;
      const auto end = std::lower_bound(g.begin(), g.end(), q.v_below, [](const BrtEntry& e, double x) { return e.v < x; });
      for (auto it = g.begin(); it != end; ++it)
        if (it->dist > q.dist_lo && it->dist < q.dist_hi) consider(all[k], *it);
    }
  }
  return finish(queries, all);
}

// Report §3.3: every cell's states padded with NaN to the longest cell, compared as whole rows
// (a NaN compares false, so padding never matches).
std::vector<SlotMatch> match_vectorized(const BrtIndex& index, double z_B, const std::vector<SlotQuery>& queries) {
  auto groups = group_by_scan(index, z_B, queries);
  std::map<std::pair<int64_t, int64_t>, size_t> cell_row;
  size_t L = 0;
  for (auto& [key, g] : groups) {
    cell_row[key] = cell_row.size();
    L = std::max(L, g.size());
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> dist(cell_row.size() * L, nan), v(cell_row.size() * L, nan);
  std::vector<const BrtEntry*> entry(cell_row.size() * L, nullptr);
  for (auto& [key, g] : groups) {
    const size_t base = cell_row[key] * L;
    for (size_t j = 0; j < g.size(); ++j) {
      dist[base + j] = g[j].dist;
      v[base + j] = g[j].v;
      entry[base + j] = &g[j];
    }
  }
  std::vector<SlotMatch> all(queries.size());
  std::vector<unsigned char> mask(L);
  for (size_t k = 0; k < queries.size(); ++k) {
    const SlotQuery& q = queries[k];
    all[k].slot = q.slot;
    const size_t base = cell_row[{q.iz, q.ig}] * L;
    for (size_t j = 0; j < L; ++j)
      mask[j] = (dist[base + j] > q.dist_lo) & (dist[base + j] < q.dist_hi) & (v[base + j] < q.v_below);
    for (size_t j = 0; j < L; ++j)
      if (mask[j]) consider(all[k], *entry[base + j]);
  }
  return finish(queries, all);
}

// throwkit's: the slot's dz window covers a few buckets of its pitch cell; in each, the
// distance window is found by bisection; only the two end buckets need the exact height test.
// Buckets with no state slower than the slot needs are skipped; best_only also skips those
// that cannot beat the best state found so far (their states are then not counted in pairs).
void match_indexed(const BrtIndex& index, double z_B, const std::vector<SlotQuery>& queries, bool best_only,
                   std::vector<SlotMatch>& out) {
  out.clear();
  int64_t iz = -1, b0 = 0, b1 = -1;  // the height window, kept while queries share a height cell
  double wlo = 0, whi = 0, inner_lo = 0, inner_hi = 0;
  for (const SlotQuery& q : queries) {
    SlotMatch m;
    m.slot = q.slot;
    if (q.iz != iz) {
      iz = q.iz;
      std::tie(wlo, whi) = index.z_cell_window(iz, z_B);
      b0 = index.bucket_of(wlo), b1 = index.bucket_of(whi);
      inner_lo = wlo + 4 * BrtIndex::kWindowSlack, inner_hi = whi - 4 * BrtIndex::kWindowSlack;
    }
    for (int64_t b = b0; b <= b1; ++b) {
      const double slowest = index.bucket_min_v(q.ig, b);
      if (!(slowest < q.v_below) || (best_only && m.row >= 0 && slowest > m.v)) continue;
      const BrtEntry* first = index.bucket_begin(q.ig, b);
      const BrtEntry* last = index.bucket_end(q.ig, b);
      first = std::upper_bound(first, last, q.dist_lo, [](double x, const BrtEntry& e) { return x < e.dist; });
      const bool edge = b == b0 || b == b1;
      for (const BrtEntry* e = first; e < last && e->dist < q.dist_hi; ++e) {
        if (!(e->v < q.v_below)) continue;
        // In an end bucket, states well inside the window are members; only those near its
        // edges (within the window's slack) need the exact binning test.
        if (edge && !(e->dz > inner_lo && e->dz < inner_hi) &&
            !(e->dz >= wlo && e->dz <= whi && index.in_z_cell(e->dz, q.iz, z_B)))
          continue;
        consider(m, *e);
      }
    }
    if (m.row >= 0) out.push_back(m);
  }
}

}  // namespace

std::vector<SlotMatch> match(Matcher m, const BrtIndex& index, double z_B, const std::vector<SlotQuery>& queries) {
  switch (m) {
    case Matcher::iterative: return match_iterative(index, z_B, queries);
    case Matcher::sorted: return match_sorted(index, z_B, queries);
    case Matcher::vectorized: return match_vectorized(index, z_B, queries);
    case Matcher::indexed: break;
  }
  std::vector<SlotMatch> out;
  match_indexed(index, z_B, queries, false, out);
  return out;
}

std::vector<SlotMatch> match_best(const BrtIndex& index, double z_B, const std::vector<SlotQuery>& queries) {
  std::vector<SlotMatch> out;
  match_indexed(index, z_B, queries, true, out);
  return out;
}

void match_best(const BrtIndex& index, double z_B, const std::vector<SlotQuery>& queries, std::vector<SlotMatch>& out) {
  match_indexed(index, z_B, queries, true, out);
}

}  // namespace throwkit::query
