// FLIPSET .tkb files (docs/FORMAT.md, "## FLIPSET"; schema in flipset_schema.hpp): the feasible
// flips of one flip-solve run as one float64 table `flips` (columns flip_columns(dof)), the
// release point and pitch per row (`release`: r, z, theta), and metadata of every option,
// assembled here from the options and the run; and what a reader of the flips needs back (the
// bottle, how it is held, where it lands).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/flip/bottle.hpp"
#include "throwkit/flip/flip_solve.hpp"
#include "throwkit/robot/robot.hpp"

namespace throwkit {

//! What a FLIPSET records besides the options and the solutions: the command and limits
//! profile of the run and how its configurations were chosen.
struct FlipsetRun {
  std::string command;              //!< the command line ("" from library code)
  std::string limits_path;          //!< limits profile the robot was loaded with (hashed)
  std::optional<Eigen::VectorXd> q; //!< one configuration given [rad]; else the grid below
  std::vector<int> grid_joints;     //!< swept joints, 1-based
  double grid_step = 0;             //!< [rad]
  Eigen::VectorXd base_q;           //!< values of the joints not swept [rad]
};

//! Writes the feasible entries of `solutions` (solved for `robot` with `options`) to PATH
//! atomically, with the provenance (tool `flip-solve`), every option and the run.
void write_flipset(const std::string& path, const RobotModel& robot, const FlipOptions& options,
                   const FlipsetRun& run, const std::vector<FlipSolution>& solutions);

//! What a FLIPSET says about its flips' bottle and landing, read back (read_flipset).
struct FlipsetFile {
  BottleParams bottle;             //!< metadata `bottle` and `gravity`
  Eigen::Vector3d bottle_axis;     //!< tip-frame axis from the top to the base (unit)
  double land_z = 0;               //!< landing surface height [m]
  double land_pitch = 0;           //!< bottle pitch at touchdown [rad]
  double grip_height = 0;          //!< top above the surface at touchdown [m]
  std::vector<Eigen::VectorXd> q;  //!< release configuration per row [rad]
  std::vector<double> land_x;      //!< top's touchdown distance from the base z axis per row [m]
};

//! Reads PATH's flips of `robot`'s arm. Errors (file_error): not a FLIPSET, made for another
//! robot or chain (require_made_for), a missing or malformed key or column.
FlipsetFile read_flipset(const std::string& path, const RobotModel& robot);

}  // namespace throwkit
