// Matching hedgehog slots with BRT states (report Alg. 2 line 3): a state matches a slot when
// it lies in the slot's (z, gamma) cell for the box height, its distance is inside the slot's
// open distance window, and its speed is below the slot's vmax minus the margin. Four matchers
// give the same answer: the report's triple loop (Alg. 4), its sorted search (Alg. 5), its
// padded-array vectorisation (§3.3) and throwkit's bucketed index (binary searches in
// BrtIndex's dz buckets). The answer, per slot with at least one match: the matching state
// of lowest speed (ties: lowest row) and the number of matching states.
#pragma once

#include <cstdint>
#include <vector>

#include "throwkit/query/brt_index.hpp"

namespace throwkit::query {

//! The four matchers.
enum class Matcher { iterative, sorted, vectorized, indexed };
//! "iterative", "sorted", "vectorized", "indexed".
const char* matcher_name(Matcher m);

//! One hedgehog slot to match.
struct SlotQuery {
  int64_t slot = 0;                  //!< flat slot index in the hedgehog
  int64_t iz = 0, ig = 0;            //!< height cell and pitch cell of the slot
  double dist_lo = 0, dist_hi = 0;   //!< a state matches when dist_lo < dist < dist_hi [m]
  double v_below = 0;                //!< ... and its speed v < v_below [m/s]
};

//! The answer for one slot.
struct SlotMatch {
  int64_t slot = 0;   //!< as in the query
  int64_t row = -1;   //!< BRT row of the lowest-speed matching state
  double v = 0;       //!< its speed [m/s]
  double dist = 0;    //!< its distance [m]
  int64_t pairs = 0;  //!< matching states of this slot
};

//! Matches every query for a box at height z_B. Returns one SlotMatch per query that has a
//! match, in query order. All matchers return identical results.
std::vector<SlotMatch> match(Matcher m, const BrtIndex& index, double z_B, const std::vector<SlotQuery>& queries);

//! The indexed matcher when only each slot's best state matters (the online search): the same
//! slot, row, v and dist as match(), but `pairs` counts only the states it looked at.
std::vector<SlotMatch> match_best(const BrtIndex& index, double z_B, const std::vector<SlotQuery>& queries);
//! The same into `out` (cleared first): a caller that keeps it allocates once, not per call.
void match_best(const BrtIndex& index, double z_B, const std::vector<SlotQuery>& queries, std::vector<SlotMatch>& out);

}  // namespace throwkit::query
