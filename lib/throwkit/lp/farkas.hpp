// Proof of infeasibility by a row multiplier y (Farkas): every feasible x of an LpProblem has
// yᵀ(Ax + r) = yᵀb with each logical r_i in its sense's range (eq: 0, le: >= 0, ge: <= 0) and
// x in its box, so when yᵀb lies outside the range yᵀ(Ax + r) can take over that box, no
// feasible x exists. The check is exact up to a rounding margin and costs one Aᵀy: a caller
// solving a stream of similar problems can try the multiplier that proved the last one
// infeasible before running the simplex (LpSimplex::duals gives it).
#pragma once

#include <Eigen/Core>

#include "throwkit/lp/lp_simplex.hpp"

namespace throwkit {

//! True when y (one entry per row) proves that `p` has no feasible point: yᵀb is outside the
//! range of yᵀ(Ax + r) by more than rel_tol times the sum of the magnitudes involved. False
//! says nothing (y may just be a poor multiplier for this problem).
bool proves_infeasible(const LpProblem& p, const Eigen::Ref<const Eigen::VectorXd>& y, double rel_tol = 1e-9);

}  // namespace throwkit
