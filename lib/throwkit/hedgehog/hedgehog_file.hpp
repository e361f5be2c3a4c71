// HEDGEHOG .tkb files (docs/FORMAT.md, "HEDGEHOG"): writing a built hedgehog with its metadata,
// reading it back, and merging the shards of one build.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "throwkit/hedgehog/hedgehog_build.hpp"
#include "throwkit/hedgehog/hedgehog_view.hpp"
#include "throwkit/io/tkb.hpp"

namespace throwkit {

using Metadata = std::vector<std::pair<std::string, std::string>>;

//! A hedgehog with its file metadata.
struct HedgehogFile {
  Hedgehog hedgehog;
  Metadata meta;
  std::vector<std::string> joint_names;
};

//! Metadata describing a build's inputs (keys of hedgehog_schema.hpp): the provenance (tool,
//! version, `command`, robot and limits paths + SHA-256, base, tip), every option, the joint
//! mesh, lp and cap. Shards of one build have equal values for all of these except `command`
//! and `shard`.
Metadata hedgehog_metadata(const HedgehogOptions& opt, const HedgehogSetup& setup, const RobotModel& robot,
                           const std::string& limits_path, const std::string& command = "");

//! Writes PATH atomically. `meta` is stored first, then the counts (hedgehog_count_keys());
//! a key the schema does not declare, or a required one missing, is internal_error.
void write_hedgehog(const std::string& path, const Hedgehog& h, const Metadata& meta,
                    const std::vector<std::string>& joint_names);

//! A validated HEDGEHOG file kept mapped: `view` points into `file` (move the whole struct, never
//! copy the view out of it).
struct MappedHedgehog {
  tkb::File file;
  HedgehogView view;
  Metadata meta;
  std::vector<std::string> joint_names;
  const int64_t* config_mesh = nullptr;  //!< [M] mesh index of each configs row, ascending
  HedgehogCounts counts;
};

//! Opens and validates PATH (the schema, shapes against the grids, config rows in range, mesh
//! indices ascending) without copying its arrays; file_error on any inconsistency.
MappedHedgehog map_hedgehog(const std::string& path);

//! The same checks, then the arrays copied into a Hedgehog (for merging and rewriting).
HedgehogFile read_hedgehog(const std::string& path);

//! Reads shards and merges them into what the unsharded build gives. Refuses (file_error, exit 3)
//! files whose options, grids or robots differ, repeated shards, missing shards, different N.
HedgehogFile merge_hedgehog_files(const std::vector<std::string>& paths);

//! Metadata keys that legitimately differ between shards of one build: the schema's `varies`
//! keys (counts, command, shard, merged_from).
bool hedgehog_key_may_differ(const std::string& key);

}  // namespace throwkit
