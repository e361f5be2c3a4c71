// A compiled MuJoCo model of a scene (scene.hpp): the MJCF text loaded through MuJoCo's virtual
// file system (MuJoCo 2.2 has no load-from-string call), with the ids of the bodies, joints and
// geoms the throw simulation drives and watches. MuJoCo's headers stay in lib/src/sim.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/robot/robot.hpp"
#include "throwkit/sim/mjcf_scene.hpp"

struct mjModel_;

namespace throwkit::sim {

//! What a geom is to the throw.
//! arm: touches the object (and the scenery); hand_probe: the planner's hand capsules, scenery only.
enum class GeomRole { object, arm, hand_probe, box_floor, box_wall, ground, mount, obstacle };

//! Owns one mjModel. Immutable after construction except move_box(); copy it for another thread.
class SimModel {
 public:
  //! Compiles the scene of `robot` with the box at `target`. A MuJoCo compile error -> internal_error
  //! with MuJoCo's message.
  SimModel(const RobotModel& robot, const SceneSpec& spec, const Eigen::Vector3d& target);
  SimModel(const SimModel& other);  //!< a deep copy (mj_copyModel)
  SimModel& operator=(const SimModel&) = delete;
  ~SimModel();

  //! Moves the box so that its opening is centred on `target` (same size; a bottle's scene has no
  //! box, and its target is only recorded).
  void move_box(const Eigen::Vector3d& target);

  const mjModel_* model() const { return m_; }
  const SceneSpec& spec() const { return spec_; }
  const Eigen::Vector3d& target() const { return target_; }
  int dof() const { return static_cast<int>(arm_qpos_.size()); }
  //! Every geom's name by id ("geomN" for an unnamed one).
  std::vector<std::string> geom_names() const;

  std::vector<int> arm_qpos_, arm_dof_;  //!< qpos / qvel address of arm joint i
  int finger_qpos_[2] = {0, 0}, finger_dof_[2] = {0, 0};
  int object_qpos_ = 0, object_dof_ = 0, object_body_ = 0, tcp_site_ = 0;
  std::vector<GeomRole> geom_role_;  //!< per geom id
  int box_geoms_[5] = {0, 0, 0, 0, 0};  //!< floor, walls xp, xn, yp, yn
  int box_count_ = 5;                   //!< box geoms in the scene: 5 (a ball's), 0 (a bottle's)

 private:
  mjModel_* m_ = nullptr;
  SceneSpec spec_;
  Eigen::Vector3d target_;
  Eigen::Vector3d box_offset_[5];  //!< box geom centres relative to the target
};

}  // namespace throwkit::sim
