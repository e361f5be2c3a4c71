// The scene as metadata keys of a file (TRAJECTORY, SIMRESULT): what a planner planned with, so
// that throw-sim builds the same world without being told again.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "throwkit/io/schema.hpp"
#include "throwkit/io/tkb.hpp"
#include "throwkit/scene/scene.hpp"

namespace throwkit::scene {

//! A scene with the ground height it was used with.
struct SceneRecord {
  Scene scene;
  double ground_z = 0;  //!< [m]
  std::string collision, collision_sha256;  //!< the arm's collision file, if one was given
};

//! The keys (all optional): mount, mount_size, ground_z, box_size, box_wall, box_floor,
//! clearance, obstacles (count; their boxes are not recorded).
std::vector<tkb::KeySpec> scene_keys();
//! Writes them.
void write_scene_meta(tkb::SchemaWriter& w, const SceneRecord& s);
//! Reads them back (nothing when the file has no `mount` key); a malformed value is file_error.
std::optional<SceneRecord> read_scene_meta(const tkb::File& f);

}  // namespace throwkit::scene
