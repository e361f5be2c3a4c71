// The BRT grouped for matching against a hedgehog (report Alg. 2 "GroupBy" by z and gamma).
// Built once per (BRT, hedgehog pitch axis): every state whose pitch atan2(v_z, v_r) falls in a
// pitch cell is kept in that cell (in row order); each cell is also cut into dz buckets whose
// states are sorted by distance, so a (dz window, distance window) query binary-searches
// instead of scanning. Membership in a height cell depends on the box height z_B (a state's
// release height is z_B + dz), so it is decided per target with in_z_cell().
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "throwkit/core/grid_axis.hpp"

namespace throwkit::query {

//! How BRT states are assigned to the hedgehog's (z, gamma) cells.
struct BrtBinning {
  Binning rule = Binning::nearest;  //!< nearest cell, or every cell within the tolerances
  double z_tol = 0.01;              //!< tolerance rule: |z_B + dz - Z_i| < z_tol [m]
  double gamma_tol = 0.2 * M_PI / 180;  //!< tolerance rule: |pitch - Gamma_g| < gamma_tol [rad]
};

//! One BRT state as the matchers see it.
struct BrtEntry {
  double dist;  //!< horizontal distance to the landing point [m]
  double dz;    //!< release height above the landing point [m]
  double v;     //!< release speed hypot(v_r, v_z) [m/s]
  int64_t row;  //!< row in the BRT's states table
};

//! The BRT cut by pitch cell, then by dz (see the file comment).
class BrtIndex {
 public:
  //! states: rows x 7 (brt::Column order). z and gamma: the hedgehog's axes. States as fast as
  //! v_limit or faster are left out (no slot can match them). bucket: dz bucket width [m] (> 0);
  //! 0 picks z's step (or 0.05 m for a one-point z axis): a height window then spans two
  //! buckets, which measured fewer instructions than quarter steps (fewer searches, same result).
  BrtIndex(const double* states, int64_t rows, const GridAxis& z, const GridAxis& gamma,
           const BrtBinning& binning, double v_limit = INFINITY, double bucket = 0);

  const GridAxis& z_axis() const { return z_; }
  const GridAxis& gamma_axis() const { return gamma_; }
  const BrtBinning& binning() const { return bin_; }
  int64_t rows() const { return rows_; }

  //! States of pitch cell g, in row order.
  const std::vector<BrtEntry>& states(int64_t g) const { return states_[g]; }
  //! Lowest and highest pitch atan2(v_z, v_r) [rad] of the states in pitch cell g (lo > hi
  //! when it has none): a speed bound per slot needs the pitches a match can have.
  std::pair<double, double> pitch_range(int64_t g) const { return pitch_range_[g]; }
  //! Whether a state of height dz belongs to height cell i for a box at height z_B.
  bool in_z_cell(double dz, int64_t i, double z_B) const;
  //! Widening of z_cell_window beyond the exact cell edges [m]: covers rounding of z_B + dz.
  static constexpr double kWindowSlack = 1e-9;
  //! dz interval [lo, hi] that can hold members of height cell i for a box at z_B (a superset;
  //! states more than 4 kWindowSlack inside it are members).
  std::pair<double, double> z_cell_window(int64_t i, double z_B) const;

  //! Bucketed view of pitch cell g: bucket b covers dz in [dz0 + b w, dz0 + (b+1) w), its
  //! states are entries()[offset(b) .. offset(b+1)) sorted by (dist, row).
  double bucket_width() const { return w_; }
  int64_t bucket_of(double dz) const;  //!< clamped to [0, buckets() - 1]
  int64_t buckets() const { return nb_; }
  const BrtEntry* bucket_begin(int64_t g, int64_t b) const { return &by_dist_[g][offset_[g][b]]; }
  const BrtEntry* bucket_end(int64_t g, int64_t b) const { return &by_dist_[g][0] + offset_[g][b + 1]; }
  //! Lowest speed in bucket b of pitch cell g (+inf when empty): a slot needing slower states
  //! skips the bucket without searching it.
  double bucket_min_v(int64_t g, int64_t b) const { return min_v_[g][b]; }

 private:
  GridAxis z_, gamma_;
  BrtBinning bin_;
  int64_t rows_ = 0;
  double w_ = 0, dz0_ = 0;
  int64_t nb_ = 1;
  std::vector<std::vector<BrtEntry>> states_, by_dist_;
  std::vector<std::pair<double, double>> pitch_range_;
  std::vector<std::vector<int64_t>> offset_;
  std::vector<std::vector<double>> min_v_;
};

}  // namespace throwkit::query
