// Which configurations of the joint mesh a shard builds. The mesh is a sequence of rows, each
// row every value of the last meshed joint with the others fixed; shard K of N takes rows
// K-1, K-1+N, K-1+2N, ... So every shard is an even sample of the whole mesh, and each cell's
// "best so far" bound in a shard rises almost as fast as in the unsharded build: a shard that
// took one contiguous range instead solved 12.8 % more LPs over 4 shards, this one 2.2 %
// (docs/hedgehog.md, "Shards").
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "throwkit/robot/joint_mesh.hpp"

namespace throwkit {

//! Runs [begin, end) of flat mesh indices, ascending and disjoint.
using MeshRuns = std::vector<std::pair<int64_t, int64_t>>;

//! Shard K of N (1-based) of `mesh`: one run per row r with r mod N = K-1 (one run of the whole
//! mesh for N = 1). Shards 1..N partition the mesh; their sizes differ by at most one row. A mesh
//! with no meshed joint is one configuration, in shard 1.
MeshRuns mesh_shard_runs(const JointMesh& mesh, int shard, int shards);

//! Configurations in `runs`.
int64_t mesh_runs_size(const MeshRuns& runs);

}  // namespace throwkit
