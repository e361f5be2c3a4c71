// The scene's options, shared by the tools that plan around it (throw-plan, throw-traj) and, in
// part, by hedgehog-build (mount and clearance only): declared once, parsed once, documented once
// (docs/robot.md, "The scene").
#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "cli/option_parser.hpp"
#include "throwkit/scene/arm_shapes.hpp"
#include "throwkit/scene/scene.hpp"

namespace throwkit::cli {

class SceneOptions : public OptionGroup {
 public:
  //! with_box: the target box, the ground, obstacles and the link radius too (planners of throws
  //! into a box); else the mount, the clearance and --no-scene only (hedgehog-build).
  explicit SceneOptions(bool with_box) : with_box_(with_box) {}

  std::vector<LongOption> options() const override;
  void parse(int id, const std::string& arg) override;
  void help(std::FILE* out) const;

  //! The scene given (mount size resolved, obstacles read from --scene FILE: exit 3 on a bad line).
  scene::Scene scene() const;
  bool enabled = true;                       //!< false with --no-scene
  double link_radius = scene::kDefaultLinkRadius;
  std::string scene_file;                    //!< --scene FILE, "" when none
  std::string collision_file;                //!< --collision FILE, "" when none
  //! The collision file's shapes (none without --collision; exit 3 on a bad line).
  std::vector<scene::NamedCapsule> collision_shapes() const;

 private:
  bool with_box_;
  scene::Scene scene_;
  std::optional<Eigen::Vector2d> pedestal_, table_;
};

}  // namespace throwkit::cli
