#include "throwkit/hedgehog/mesh_shard.hpp"

namespace throwkit {

MeshRuns mesh_shard_runs(const JointMesh& mesh, int shard, int shards) {
  MeshRuns runs;
  const int64_t S = mesh.size();
  if (mesh.count.empty()) {
    if (shard == 1 && S > 0) runs.push_back({0, S});
    return runs;
  }
  const int64_t row = mesh.count.back(), rows = S / row;
  if (shards == 1) {
    runs.push_back({0, S});
    return runs;
  }
  for (int64_t r = shard - 1; r < rows; r += shards) runs.push_back({r * row, (r + 1) * row});
  return runs;
}

int64_t mesh_runs_size(const MeshRuns& runs) {
  int64_t n = 0;
  for (const auto& r : runs) n += r.second - r.first;
  return n;
}

}  // namespace throwkit
