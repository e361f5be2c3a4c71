// Loading the scene's MJCF text through MuJoCo's virtual file system and looking up the ids.
#include "throwkit/sim/sim_model.hpp"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>

#include "throwkit/core/error.hpp"

namespace throwkit::sim {

namespace {

const char* const kBoxGeoms[5] = {"box_floor", "box_wall_xp", "box_wall_xn", "box_wall_yp", "box_wall_yn"};

// MuJoCo's default handlers print to stdout and append to MUJOCO_LOG.TXT in the working folder.
// Warnings (e.g. too many contacts) are counted in mjData::warning; a MuJoCo error cannot return
// to the caller (mju_error must not return): one line on stderr and exit status 4.
void quiet_warning(const char*) {}
[[noreturn]] void fatal_error(const char* msg) {
  std::fprintf(stderr, "MuJoCo internal error: %s\n", msg);
  std::_Exit(4);
}
void install_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = quiet_warning;
    mju_user_error = fatal_error;
  });
}

mjModel* compile(const std::string& xml) {
  install_handlers();
  // mjVFS holds 2000 file names of 1000 bytes: on the heap, not the stack
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "throwkit_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw internal_error("MuJoCo: cannot make a virtual file for the scene");
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), err, sizeof err);
  mj_deleteVFS(vfs.get());
  if (!m) throw internal_error(std::string("MuJoCo cannot compile the scene: ") + err);
  return m;
}

int id_of(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw internal_error("MuJoCo scene has no '" + name + "'");
  return id;
}

}  // namespace

SimModel::SimModel(const RobotModel& robot, const SceneSpec& spec, const Eigen::Vector3d& target)
    : spec_(spec), target_(target) {
  m_ = compile(scene_mjcf(robot, spec, target));
  const int n = robot.dof();
  for (int i = 1; i <= n; ++i) {
    const int j = id_of(m_, mjOBJ_JOINT, "arm_joint" + std::to_string(i));
    arm_qpos_.push_back(m_->jnt_qposadr[j]);
    arm_dof_.push_back(m_->jnt_dofadr[j]);
  }
  const char* fingers[2] = {"finger_joint_left", "finger_joint_right"};
  for (int k = 0; k < 2; ++k) {
    const int j = id_of(m_, mjOBJ_JOINT, fingers[k]);
    finger_qpos_[k] = m_->jnt_qposadr[j];
    finger_dof_[k] = m_->jnt_dofadr[j];
  }
  const int fj = id_of(m_, mjOBJ_JOINT, "object_free");
  object_qpos_ = m_->jnt_qposadr[fj];
  object_dof_ = m_->jnt_dofadr[fj];
  object_body_ = id_of(m_, mjOBJ_BODY, "object");
  tcp_site_ = id_of(m_, mjOBJ_SITE, "tcp");
  geom_role_.assign(static_cast<std::size_t>(m_->ngeom), GeomRole::arm);
  geom_role_[static_cast<std::size_t>(id_of(m_, mjOBJ_GEOM, "object"))] = GeomRole::object;
  geom_role_[static_cast<std::size_t>(id_of(m_, mjOBJ_GEOM, "ground"))] = GeomRole::ground;
  const int mount = mj_name2id(m_, mjOBJ_GEOM, "mount");
  if (mount >= 0) geom_role_[static_cast<std::size_t>(mount)] = GeomRole::mount;
  for (int g = 0; g < m_->ngeom; ++g) {  // the planner's hand capsules: the scene writes them with contype 8
    if (m_->geom_contype[g] == 8) geom_role_[static_cast<std::size_t>(g)] = GeomRole::hand_probe;
    const char* name = mj_id2name(m_, mjOBJ_GEOM, g);
    if (name && std::string(name).rfind("obstacle_", 0) == 0) geom_role_[static_cast<std::size_t>(g)] = GeomRole::obstacle;
  }
  // the box geoms' centres relative to the target (as in scene_mjcf), set the same way for every
  // target so that a throw's result does not depend on where the model was compiled
  const double hx = spec.box.size.x() / 2, hy = spec.box.size.y() / 2, h = spec.box.size.z(), w = spec.box.wall;
  const Eigen::Vector3d offsets[5] = {{0, 0, -h - spec.box.floor / 2}, {hx + w / 2, 0, -h / 2}, {-hx - w / 2, 0, -h / 2},
                                      {0, hy + w / 2, -h / 2}, {0, -hy - w / 2, -h / 2}};
  box_count_ = spec.object.kind == ObjectKind::ball ? 5 : 0;
  for (int k = 0; k < box_count_; ++k) {
    box_geoms_[k] = id_of(m_, mjOBJ_GEOM, kBoxGeoms[k]);
    geom_role_[static_cast<std::size_t>(box_geoms_[k])] = k == 0 ? GeomRole::box_floor : GeomRole::box_wall;
    box_offset_[k] = offsets[k];
  }
  move_box(target);
}

std::vector<std::string> SimModel::geom_names() const {
  std::vector<std::string> out;
  for (int g = 0; g < m_->ngeom; ++g) {
    const char* name = mj_id2name(m_, mjOBJ_GEOM, g);
    out.push_back(name ? name : "geom" + std::to_string(g));
  }
  return out;
}

SimModel::SimModel(const SimModel& o)
    : arm_qpos_(o.arm_qpos_), arm_dof_(o.arm_dof_), object_qpos_(o.object_qpos_), object_dof_(o.object_dof_),
      object_body_(o.object_body_), tcp_site_(o.tcp_site_), geom_role_(o.geom_role_), box_count_(o.box_count_), spec_(o.spec_),
      target_(o.target_) {
  for (int k = 0; k < 2; ++k) {
    finger_qpos_[k] = o.finger_qpos_[k];
    finger_dof_[k] = o.finger_dof_[k];
  }
  for (int k = 0; k < 5; ++k) {
    box_geoms_[k] = o.box_geoms_[k];
    box_offset_[k] = o.box_offset_[k];
  }
  m_ = mj_copyModel(nullptr, o.m_);
  if (!m_) throw internal_error("MuJoCo: cannot copy the model");
}

SimModel::~SimModel() { mj_deleteModel(m_); }

void SimModel::move_box(const Eigen::Vector3d& target) {
  for (int k = 0; k < box_count_; ++k) {
    const Eigen::Vector3d p = target + box_offset_[k];
    for (int a = 0; a < 3; ++a) m_->geom_pos[3 * box_geoms_[k] + a] = p[a];
  }
  target_ = target;
}

}  // namespace throwkit::sim
