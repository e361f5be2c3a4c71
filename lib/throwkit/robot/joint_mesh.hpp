// The hedgehog's joint mesh (report Alg. 1/3 "ComputeMesh"): a regular grid over the joints
// that move the tip, other joints held at fixed values; flat index with the last meshed joint
// fastest. Also the incremental position-only FK over contiguous index ranges.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/robot/revolute_chain.hpp"

namespace throwkit {

//! Which joints a mesh varies and where the others are held.
struct JointSelection {
  std::vector<int> meshed;  //!< chain joint indices (0-based, ascending) that the mesh varies
  Eigen::VectorXd q_hold;   //!< every joint's held value [rad] (meshed entries unused)
  std::vector<std::string> notes;  //!< why each held joint is held ("joint 1: vertical axis ...")
};

//! Automatic choice (the report's for the Panda: joints 2-6): a joint whose axis passes through
//! the tip at every tested configuration cannot move the tip point and is held at 0 (clamped
//! into its limits); the first joint is held at 0 when its axis is vertical, because the query
//! turns it online. Tested at 64 configurations from a fixed seed within [q_min, q_max].
JointSelection select_mesh_joints(const RevoluteChain& chain, const Eigen::VectorXd& q_min,
                                  const Eigen::VectorXd& q_max, const std::vector<std::string>& names);
//! True when the first joint's axis is parallel to the base z axis (to 1e-9).
bool first_joint_vertical(const RevoluteChain& chain);

//! A regular joint mesh.
struct JointMesh {
  std::vector<int> joints;       //!< meshed chain joints (0-based)
  std::vector<double> start;     //!< first value per meshed joint [rad]
  std::vector<double> step;      //!< spacing [rad]
  std::vector<int64_t> count;    //!< values per meshed joint
  Eigen::VectorXd q_hold;        //!< all joints [rad]; meshed entries overwritten by config()

  //! Mesh from q_min + margin to q_max - margin in steps of dq: floor(range/dq + 1e-9) + 1
  //! values per joint. Throws ValueError ("dq", "joint_margin", "mesh_joints") for dq <= 0,
  //! margin < 0, margins that leave a joint no range or a joint not in the chain.
  static JointMesh make(const JointSelection& sel, const Eigen::VectorXd& q_min, const Eigen::VectorXd& q_max,
                        double dq, double margin, const std::vector<std::string>& names);

  int dof() const { return static_cast<int>(q_hold.size()); }
  //! Number of configurations (saturates at INT64_MAX).
  int64_t size() const;
  //! Joint vector of flat index (last meshed joint fastest) into q (dof() entries).
  void config(int64_t index, double* q) const;
  //! Value k of meshed joint j [rad] (multiplication, not accumulation).
  double value(int j, int64_t k) const { return start[j] + static_cast<double>(k) * step[j]; }
  //! "joint2=-1.7628:0.3:12 ..." with format_double (shortest exact), for metadata.
  std::string describe(const std::vector<std::string>& names) const;
};

//! Tip positions of consecutive mesh points, incremental over the mesh digits: a prefix frame per
//! meshed joint is recomputed only when that joint's digit changes.
class MeshPositions {
 public:
  //! `chain` is the full chain; held joints are folded in at mesh.q_hold.
  MeshPositions(const RevoluteChain& chain, const JointMesh& mesh);

  //! Calls f(index, p) for index in [begin, end) in order, p the tip position [m].
  template <class F>
  void for_range(int64_t begin, int64_t end, F&& f) const {
    if (begin >= end) return;
    const int k = static_cast<int>(count_.size());
    if (k == 0) {
      f(begin, reduced_.links()[0].t);
      return;
    }
    std::vector<int64_t> digit(k);
    int64_t rest = begin;
    for (int j = k - 1; j >= 0; --j) {
      digit[j] = rest % count_[j];
      rest /= count_[j];
    }
    std::vector<Rigid> prefix(k);  // prefix[j] = E0 Rz(q_0) ... E_j (before joint j turns)
    const auto& E = reduced_.links();
    prefix[0] = E[0];
    for (int j = 1; j < k; ++j) prefix[j] = prefix[j - 1].rotz(cs_[j - 1][2 * digit[j - 1]], cs_[j - 1][2 * digit[j - 1] + 1]) * E[j];
    const Eigen::Vector3d& tail = E[k].t;
    for (int64_t index = begin; index < end; ++index) {
      const Rigid& T = prefix[k - 1];
      const double c = cs_[k - 1][2 * digit[k - 1]], s = cs_[k - 1][2 * digit[k - 1] + 1];
      const Eigen::Vector3d v(c * tail.x() - s * tail.y(), s * tail.x() + c * tail.y(), tail.z());
      f(index, Eigen::Vector3d(T.R * v + T.t));
      // Odometer: bump the last digit, carry, then rebuild the prefixes below the carry.
      int j = k - 1;
      while (j >= 0 && ++digit[j] == count_[j]) {
        digit[j] = 0;
        --j;
      }
      if (j < 0) break;
      for (int l = j + 1; l < k; ++l)
        prefix[l] = prefix[l - 1].rotz(cs_[l - 1][2 * digit[l - 1]], cs_[l - 1][2 * digit[l - 1] + 1]) * E[l];
    }
  }

 private:
  RevoluteChain reduced_;
  std::vector<int64_t> count_;
  std::vector<std::vector<double>> cs_;  // per meshed joint: cos, sin of each value
};

}  // namespace throwkit
