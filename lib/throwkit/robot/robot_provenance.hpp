// The robot part of a file's provenance (io/provenance.hpp): URDF path and SHA-256, limits
// profile path and SHA-256, chain links of a loaded robot.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "throwkit/io/provenance.hpp"
#include "throwkit/io/tkb.hpp"
#include "throwkit/robot/robot.hpp"

namespace throwkit {

//! Provenance of a file computed for `robot` with the limits profile at `limits_path` (hashed
//! here; a missing file is input_error). `tool` and `command` are left to the caller.
tkb::Provenance robot_provenance(const RobotModel& robot, const std::string& limits_path);

//! Joint values in `f` are of one arm: file_error naming the file when its `robot_sha256` is not
//! `robot`'s URDF's or its `base`/`tip` are another chain's. A file without the keys (hand-made)
//! is taken as it is.
void require_made_for(const tkb::File& f, const RobotModel& robot);

}  // namespace throwkit

namespace throwkit {

//! The robot a file was made for, from its provenance keys (`robot`, `robot_sha256`, `limits`,
//! `limits_sha256`, `base`, `tip`): the recorded paths when those files still have the recorded
//! SHA-256, else the shipped robot (share_dir()/robots) whose URDF and profile have them (a moved
//! install prefix). Given paths (`urdf`, `limits` non-empty) are used instead and must have the
//! recorded SHA-256: file_error naming both files otherwise. Without provenance keys, the given
//! paths or the shipped default. `file` names the file in messages.
RobotSetup robot_for_file(const std::vector<std::pair<std::string, std::string>>& meta, const std::string& file, const std::string& urdf,
                          const std::string& limits, const std::string& base, const std::string& tip);

}  // namespace throwkit
