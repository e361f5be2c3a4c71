// The SIMRESULT .tkb file: throw-sim's result rows with the run's scene and trial settings
// (docs/FORMAT.md; schema in simresult_schema.hpp).
#pragma once

#include <string>
#include <vector>

#include "throwkit/io/provenance.hpp"
#include "throwkit/io/schema.hpp"
#include "throwkit/sim/mjcf_scene.hpp"
#include "throwkit/sim/sim_batch.hpp"

namespace throwkit::sim {

//! What a SIMRESULT file records of its run besides the rows.
struct SimresultMeta {
  std::vector<std::string> geoms;  //!< the model's geom names by id
  tkb::Provenance provenance;
  std::string trajectory, trajectory_sha256;
  std::string flipset, flipset_sha256;  //!< the FLIPSET of a bottle flip run ("" for a ball's)
  SceneSpec scene;
  BatchOptions batch;
};

//! Builds the file; rows[i] is the THROWSET row of results[i]'s throw.
tkb::SchemaWriter make_simresult_writer(const std::vector<TrialResult>& results, const std::vector<long>& rows,
                                        const SimresultMeta& meta);

}  // namespace throwkit::sim
