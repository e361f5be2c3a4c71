// Private to lib/: the one bounded-variable primal simplex (docs/lp.md), written once as a
// template on the row count. LpSimplex uses Rows = 0 (row count known at run time);
// FullSpeedLp uses Rows = 3 so every row loop has a constant trip count and unrolls.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "throwkit/lp/lp_simplex.hpp"

namespace throwkit::detail {

template <int Rows>
class SimplexKernel {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  //! Pivots between refactorisations of the basis inverse.
  static constexpr int kRefactorEvery = 50;

  SimplexKernel(int max_rows, int max_cols)
      : mmax_(Rows > 0 ? Rows : max_rows), nmax_(max_cols) {
    const std::size_t nt = static_cast<std::size_t>(mmax_ + nmax_);
    const std::size_t mm = static_cast<std::size_t>(mmax_) * static_cast<std::size_t>(mmax_);
    binv_.assign(mm, 0.0);
    work_.assign(mm, 0.0);
    minv_.assign(mm, 0.0);
    pos_s_.assign(static_cast<std::size_t>(mmax_), 0);
    rows_u_.assign(static_cast<std::size_t>(mmax_), 0);
    col_s_.assign(static_cast<std::size_t>(mmax_), nullptr);
    arow_.assign(static_cast<std::size_t>(mmax_), 0.0);
    covered_.assign(static_cast<std::size_t>(mmax_), 0);
    head_.assign(static_cast<std::size_t>(mmax_), 0);
    cb_.assign(static_cast<std::size_t>(mmax_), 0.0);
    y_.assign(static_cast<std::size_t>(mmax_), 0.0);
    alpha_.assign(static_cast<std::size_t>(mmax_), 0.0);
    rhs_.assign(static_cast<std::size_t>(mmax_), 0.0);
    x_.assign(nt, 0.0);
    lo_.assign(nt, 0.0);
    hi_.assign(nt, 0.0);
    c_.assign(nt, 0.0);
    stat_.assign(nt, VarStatus::at_zero);
    rejected_.assign(nt, 0);
  }

  int max_rows() const { return mmax_; }
  int max_cols() const { return nmax_; }
  int rows() const { return Rows > 0 ? Rows : m_; }
  int cols() const { return n_; }
  bool has_basis() const { return has_basis_; }
  const double* x() const { return x_.data(); }
  const double* duals() const { return y_.data(); }  //!< y of the last pricing
  double* lower() { return lo_.data(); }
  double* upper() { return hi_.data(); }
  double* cost() { return c_.data(); }
  VarStatus* status() { return stat_.data(); }
  const VarStatus* status() const { return stat_.data(); }

  //! Set the problem shape and data pointers (A column-major with leading dimension lda,
  //! b of size m). Bounds and costs of the n structurals go through lower()/upper()/cost()
  //! after this call; the row logicals' bounds are set here from `sense` (nullptr: all eq).
  //! Pointers are used only until the next load().
  void load(int m, int n, const double* A, int lda, const double* b, const RowSense* sense) {
    if (m != m_ || n != n_) has_basis_ = false;
    m_ = m;
    n_ = n;
    A_ = A;
    lda_ = lda;
    b_ = b;
    for (int i = 0; i < m; ++i) {
      const int k = n + i;
      const RowSense s = sense ? sense[i] : RowSense::eq;
      // Logical r_i with A_i x + r_i = b_i.
      lo_[k] = (s == RowSense::ge) ? -kInf : 0.0;
      hi_[k] = (s == RowSense::le) ? kInf : 0.0;
      c_[k] = 0.0;
    }
  }

  //! Forget the basis.
  void forget() { has_basis_ = false; }
  //! Mark the stored basis valid (after the caller wrote status()).
  void adopt_basis() { has_basis_ = true; }

  //! Prepare a start: the stored basis when warm (returns true), else the slack basis with
  //! every structural at the point of its box nearest 0.
  bool start(bool warm) {
    if (warm && has_basis_) {
      fill_head();
      for (int j = 0; j < n_ + rows(); ++j)
        if (stat_[j] != VarStatus::basic) place_nonbasic(j);
      if (refactor()) {
        compute_basics();
        return true;
      }
    }
    cold_basis();
    return false;
  }

  //! Run phases 1 and 2 from the prepared start. `iterations` counts pivots and bound flips.
  //! After `bland_after` consecutive degenerate steps pricing uses Bland's rule (0: always).
  LpStatus run(int max_iterations, int bland_after, const LpTolerances& tol, int& iterations) {
    const int m = rows();
    const int nt = n_ + m;
    int since_refactor = 0;
    int degenerate = 0;
    bool bland = bland_after <= 0;
    iterations = 0;
    for (;;) {
      // Phase 1 costs (+1 below lower, -1 above upper) while any basic is infeasible.
      bool phase1 = false;
      for (int i = 0; i < m; ++i) {
        const int v = head_[i];
        const double xv = x_[v];
        double cb = 0.0;
        if (xv < lo_[v] - tol.primal * (1.0 + std::abs(lo_[v])))
          cb = 1.0;
        else if (xv > hi_[v] + tol.primal * (1.0 + std::abs(hi_[v])))
          cb = -1.0;
        phase1 = phase1 || cb != 0.0;
        cb_[i] = cb;
      }
      if (!phase1)
        for (int i = 0; i < m; ++i) cb_[i] = c_[head_[i]];
      // y = B^-T c_B.
      for (int k = 0; k < m; ++k) y_[k] = 0.0;
      for (int i = 0; i < m; ++i) {
        const double cb = cb_[i];
        if (cb == 0.0) continue;
        const double* row = &binv_[static_cast<std::size_t>(i * m)];
        for (int k = 0; k < m; ++k) y_[k] += cb * row[k];
      }
      // Pricing: Dantzig (largest |d_j|), or Bland (lowest index) after degenerate stalls.
      int q = -1;
      int dir = 0;
      double best = 0.0;
      for (int j = 0; j < nt; ++j) {
        const VarStatus s = stat_[j];
        if (s == VarStatus::basic || rejected_[j] || lo_[j] == hi_[j]) continue;
        double d = phase1 ? 0.0 : c_[j];
        d -= dot_column(j);
        int dj = 0;
        if (d > tol.dual && s != VarStatus::at_upper)
          dj = 1;
        else if (d < -tol.dual && s != VarStatus::at_lower)
          dj = -1;
        if (dj == 0) continue;
        const double score = std::abs(d);
        if (score > best) {
          best = score;
          q = j;
          dir = dj;
          if (bland) break;
        }
      }
      if (q < 0) {
        if (since_refactor > 0) {  // confirm on a fresh inverse before stopping
          refresh();
          since_refactor = 0;
          continue;
        }
        return phase1 ? LpStatus::infeasible : LpStatus::optimal;
      }
      if (iterations >= max_iterations) return LpStatus::iteration_limit;

      // alpha = B^-1 a_q; basics move by -dir * t * alpha.
      column_ftran(q);
      double t = dir > 0 ? hi_[q] - x_[q] : x_[q] - lo_[q];
      int r = -1;
      bool r_upper = false;
      double r_pivot = 0.0;
      for (int i = 0; i < m; ++i) {
        const double a = alpha_[i];
        if (std::abs(a) <= tol.pivot) continue;
        const int v = head_[i];
        const double rate = -dir * a;
        const double xv = x_[v];
        double bound;
        bool upper;
        if (rate < 0.0) {
          if (xv > hi_[v] + tol.primal * (1.0 + std::abs(hi_[v]))) {
            bound = hi_[v];  // phase 1: infeasible above, becomes feasible at its upper bound
            upper = true;
          } else if (xv >= lo_[v] - tol.primal * (1.0 + std::abs(lo_[v]))) {
            bound = lo_[v];
            upper = false;
          } else {
            continue;  // below lower and falling: priced in phase 1, never blocks
          }
        } else {
          if (xv < lo_[v] - tol.primal * (1.0 + std::abs(lo_[v]))) {
            bound = lo_[v];
            upper = false;
          } else if (xv <= hi_[v] + tol.primal * (1.0 + std::abs(hi_[v]))) {
            bound = hi_[v];
            upper = true;
          } else {
            continue;
          }
        }
        if (std::isinf(bound)) continue;
        const double ti = std::max(0.0, (bound - xv) / rate);
        const double eps = 1e-12 * (1.0 + t);
        bool take;
        if (r < 0)
          take = ti < t;  // on a tie with the entering variable's own range, flip it instead
        else if (ti < t - eps)
          take = true;
        else if (ti <= t + eps)  // tie: Bland takes the lowest variable index, else the largest pivot
          take = bland ? v < head_[r] : std::abs(a) > std::abs(r_pivot);
        else
          take = false;
        if (take) {
          t = std::min(t, ti);
          r = i;
          r_upper = upper;
          r_pivot = a;
        }
      }
      if (r < 0 && std::isinf(t)) {
        if (!phase1) return LpStatus::unbounded;
        rejected_[q] = 1;  // numerically flat phase-1 direction: skip this column once
        continue;
      }
      ++iterations;
      for (int i = 0; i < m; ++i) x_[head_[i]] -= dir * t * alpha_[i];
      if (r < 0) {  // bound flip of the entering variable, basis unchanged
        x_[q] = dir > 0 ? hi_[q] : lo_[q];
        stat_[q] = dir > 0 ? VarStatus::at_upper : VarStatus::at_lower;
        ++since_refactor;  // basics were updated incrementally: recompute them before stopping
      } else {
        x_[q] += dir * t;
        const int p = head_[r];
        x_[p] = r_upper ? hi_[p] : lo_[p];
        stat_[p] = (r_upper && lo_[p] != hi_[p]) ? VarStatus::at_upper : VarStatus::at_lower;
        stat_[q] = VarStatus::basic;
        head_[r] = q;
        pivot(r);
        if (++since_refactor >= kRefactorEvery) {
          refresh();
          since_refactor = 0;
        }
      }
      for (int j = 0; j < nt; ++j) rejected_[j] = 0;
      if (t <= 1e-12) {
        bland = ++degenerate >= bland_after;
      } else {
        degenerate = 0;
        bland = bland_after <= 0;
      }
    }
  }

 private:
  // a_j · y: structural column of A or unit column of a logical.
  double dot_column(int j) const {
    const int m = rows();
    if (j >= n_) return y_[j - n_];
    const double* a = A_ + static_cast<std::ptrdiff_t>(j) * lda_;
    double s = 0.0;
    for (int i = 0; i < m; ++i) s += a[i] * y_[i];
    return s;
  }

  // alpha = B^-1 a_q.
  void column_ftran(int q) {
    const int m = rows();
    if (q >= n_) {
      const int k = q - n_;
      for (int i = 0; i < m; ++i) alpha_[i] = binv_[static_cast<std::size_t>(i * m + k)];
      return;
    }
    const double* a = A_ + static_cast<std::ptrdiff_t>(q) * lda_;
    for (int i = 0; i < m; ++i) {
      const double* row = &binv_[static_cast<std::size_t>(i * m)];
      double s = 0.0;
      for (int k = 0; k < m; ++k) s += row[k] * a[k];
      alpha_[i] = s;
    }
  }

  // Replace basis column r (alpha = B^-1 a_q already in alpha_): Gauss-Jordan on B^-1's rows.
  void pivot(int r) {
    const int m = rows();
    double* pr = &binv_[static_cast<std::size_t>(r * m)];
    const double inv = 1.0 / alpha_[r];
    for (int k = 0; k < m; ++k) pr[k] *= inv;
    for (int i = 0; i < m; ++i) {
      if (i == r || alpha_[i] == 0.0) continue;
      double* pi = &binv_[static_cast<std::size_t>(i * m)];
      const double f = alpha_[i];
      for (int k = 0; k < m; ++k) pi[k] -= f * pr[k];
    }
  }

  void fill_head() {
    int i = 0;
    for (int j = 0; j < n_ + rows(); ++j)
      if (stat_[j] == VarStatus::basic) head_[i++] = j;
  }

  // Nonbasic value from its status, adjusted to the current bounds.
  void place_nonbasic(int j) {
    const double lo = lo_[j], hi = hi_[j];
    VarStatus s = stat_[j];
    if (s == VarStatus::at_lower && std::isinf(lo)) s = VarStatus::at_upper;
    if (s == VarStatus::at_upper && std::isinf(hi)) s = std::isinf(lo) ? VarStatus::at_zero : VarStatus::at_lower;
    if (s == VarStatus::at_zero) {
      const double v = std::min(std::max(0.0, lo), hi);
      s = (v == lo) ? VarStatus::at_lower : (v == hi) ? VarStatus::at_upper : VarStatus::at_zero;
    }
    stat_[j] = s;
    x_[j] = s == VarStatus::at_lower ? lo : s == VarStatus::at_upper ? hi : 0.0;
  }

  void cold_basis() {
    const int m = rows();
    for (int j = 0; j < n_; ++j) {
      stat_[j] = VarStatus::at_zero;
      place_nonbasic(j);
    }
    for (int i = 0; i < m; ++i) {
      stat_[n_ + i] = VarStatus::basic;
      head_[i] = n_ + i;
    }
    for (int i = 0; i < m; ++i)
      for (int k = 0; k < m; ++k) binv_[static_cast<std::size_t>(i * m + k)] = i == k ? 1.0 : 0.0;
    compute_basics();
    has_basis_ = true;
  }

  // B^-1 from scratch; false when B is singular. A basic logical's column is a unit vector, so
  // only W, the structural basic columns on the rows no basic logical covers, is inverted (by
  // Gauss-Jordan with partial pivoting): with M = W^-1, a structural position's row of B^-1 is
  // its row of M on the uncovered rows, and a logical position's (row i) is e_i - A_i,S M.
  // A warm start refactors every solve, and most of a basis is logicals: s^3 instead of m^3.
  bool refactor() {
    const int m = rows();
    int s = 0;
    for (int i = 0; i < m; ++i) covered_[i] = 0;
    for (int k = 0; k < m; ++k) {
      const int v = head_[k];
      if (v >= n_) covered_[v - n_] = 1;
      else pos_s_[s++] = k;
    }
    int u = 0;  // ends equal to s: each logical covers its own row
    for (int i = 0; i < m; ++i)
      if (!covered_[i]) rows_u_[u++] = i;
    // W (row-major s x s) in work_, M = W^-1 built in minv_.
    for (int b = 0; b < s; ++b) col_s_[b] = A_ + static_cast<std::ptrdiff_t>(head_[pos_s_[b]]) * lda_;
    for (int a = 0; a < s; ++a)
      for (int b = 0; b < s; ++b) {
        work_[static_cast<std::size_t>(a * s + b)] = col_s_[b][rows_u_[a]];
        minv_[static_cast<std::size_t>(a * s + b)] = a == b ? 1.0 : 0.0;
      }
    for (int k = 0; k < s; ++k) {
      int p = k;
      for (int i = k + 1; i < s; ++i)
        if (std::abs(work_[static_cast<std::size_t>(i * s + k)]) > std::abs(work_[static_cast<std::size_t>(p * s + k)]))
          p = i;
      const double piv = work_[static_cast<std::size_t>(p * s + k)];
      if (!(std::abs(piv) > 1e-11)) return false;
      if (p != k)
        for (int c = 0; c < s; ++c) {
          std::swap(work_[static_cast<std::size_t>(p * s + c)], work_[static_cast<std::size_t>(k * s + c)]);
          std::swap(minv_[static_cast<std::size_t>(p * s + c)], minv_[static_cast<std::size_t>(k * s + c)]);
        }
      const double inv = 1.0 / piv;
      for (int c = 0; c < s; ++c) {
        work_[static_cast<std::size_t>(k * s + c)] *= inv;
        minv_[static_cast<std::size_t>(k * s + c)] *= inv;
      }
      for (int i = 0; i < s; ++i) {
        if (i == k) continue;
        const double f = work_[static_cast<std::size_t>(i * s + k)];
        if (f == 0.0) continue;
        for (int c = 0; c < s; ++c) {
          work_[static_cast<std::size_t>(i * s + c)] -= f * work_[static_cast<std::size_t>(k * s + c)];
          minv_[static_cast<std::size_t>(i * s + c)] -= f * minv_[static_cast<std::size_t>(k * s + c)];
        }
      }
    }
    for (std::size_t e = 0; e < static_cast<std::size_t>(m) * static_cast<std::size_t>(m); ++e) binv_[e] = 0.0;
    for (int b = 0; b < s; ++b) {
      double* row = &binv_[static_cast<std::size_t>(pos_s_[b] * m)];
      for (int a = 0; a < s; ++a) row[rows_u_[a]] = minv_[static_cast<std::size_t>(b * s + a)];
    }
    for (int k = 0; k < m; ++k) {
      const int v = head_[k];
      if (v < n_) continue;
      const int i = v - n_;
      double* row = &binv_[static_cast<std::size_t>(k * m)];
      row[i] = 1.0;
      for (int b = 0; b < s; ++b) arow_[b] = col_s_[b][i];  // A_i,S
      for (int a = 0; a < s; ++a) {
        double acc = 0.0;
        for (int b = 0; b < s; ++b) acc += arow_[b] * minv_[static_cast<std::size_t>(b * s + a)];
        row[rows_u_[a]] = -acc;
      }
    }
    return true;
  }

  // x_B = B^-1 (b - N x_N).
  void compute_basics() {
    const int m = rows();
    for (int i = 0; i < m; ++i) rhs_[i] = b_[i];
    for (int j = 0; j < n_ + m; ++j) {
      if (stat_[j] == VarStatus::basic) continue;
      const double xj = x_[j];
      if (xj == 0.0) continue;
      if (j >= n_) {
        rhs_[j - n_] -= xj;
      } else {
        const double* a = A_ + static_cast<std::ptrdiff_t>(j) * lda_;
        for (int i = 0; i < m; ++i) rhs_[i] -= a[i] * xj;
      }
    }
    for (int i = 0; i < m; ++i) {
      const double* row = &binv_[static_cast<std::size_t>(i * m)];
      double s = 0.0;
      for (int k = 0; k < m; ++k) s += row[k] * rhs_[k];
      x_[head_[i]] = s;
    }
  }

  // Refactor + recompute basics; on a singular basis (numerical breakdown) restart cold.
  void refresh() {
    if (refactor())
      compute_basics();
    else
      cold_basis();
  }

  int mmax_, nmax_;
  int m_ = 0, n_ = 0;
  const double* A_ = nullptr;
  int lda_ = 0;
  const double* b_ = nullptr;
  bool has_basis_ = false;
  std::vector<double> binv_, work_, minv_;  // row-major m x m (work_, minv_: refactor scratch)
  std::vector<int> pos_s_, rows_u_;  // refactor: structural basis positions, uncovered rows
  std::vector<const double*> col_s_;  // refactor: their columns of A
  std::vector<double> arow_;          // refactor: one row of A on those columns
  std::vector<unsigned char> covered_;  // refactor: rows with a basic logical
  std::vector<int> head_;            // basic variable of each row
  std::vector<double> cb_, y_, alpha_, rhs_;
  std::vector<double> x_, lo_, hi_, c_;  // n structurals then m logicals
  std::vector<VarStatus> stat_;
  std::vector<unsigned char> rejected_;
};

}  // namespace throwkit::detail
