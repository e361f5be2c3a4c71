// Release states from a THROWSET or FLIPSET file, columns by name.
#include "throwkit/trajectory/release_input.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "throwkit/core/error.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/io/tkb.hpp"
#include "throwkit/robot/robot_provenance.hpp"

namespace throwkit::trajectory {

std::vector<ReleaseRow> read_release_states(const std::string& path, const RobotModel& robot, long only) {
  const int dof = robot.dof();
  const tkb::File f = tkb::File::open(path);
  if (f.kind() != kKindThrowset && f.kind() != tkb::kKindFlipset)
    throw file_error(path, "is a " + f.kind() + " file, need a THROWSET or FLIPSET file");
  // another robot's (or chain's) release states would be planned as if they were this one's
  require_made_for(f, robot);
  const std::string array = f.kind() == kKindThrowset ? "throws" : "flips";
  const tkb::ArrayInfo& a = f.require(array, tkb::DType::f64, 2);
  const auto col = [&](const std::string& name, bool required) -> long {
    const auto it = std::find(a.columns.begin(), a.columns.end(), name);
    if (it == a.columns.end()) {
      if (required) throw file_error(path, "array '" + array + "' has no column '" + name + "'");
      return -1;
    }
    return it - a.columns.begin();
  };
  std::vector<long> cq(dof), cdq(dof), cddq(dof);
  for (int i = 0; i < dof; ++i) {
    cq[i] = col("q" + std::to_string(i + 1), true);
    cdq[i] = col("dq" + std::to_string(i + 1), true);
    cddq[i] = col("ddq" + std::to_string(i + 1), false);
  }
  const long tx = col("target_x", false), ty = col("target_y", false), tz = col("target_z", false);
  const auto M = f.matrix<double>(array);
  if (only >= M.rows())
    throw ValueError("row", "row " + std::to_string(only) + " is past the last row (" + std::to_string(M.rows()) + " rows)");
  std::vector<ReleaseRow> out;
  const long first = only >= 0 ? only : 0, last = only >= 0 ? only + 1 : static_cast<long>(M.rows());
  for (long r = first; r < last; ++r) {
    ReleaseRow t;
    t.row = r;
    t.ball = f.kind() == kKindThrowset;
    t.q.resize(dof);
    t.dq.resize(dof);
    t.ddq.resize(dof);
    for (int i = 0; i < dof; ++i) {
      t.q[i] = M(r, cq[i]);
      t.dq[i] = M(r, cdq[i]);
      t.ddq[i] = cddq[i] >= 0 ? M(r, cddq[i]) : 0;
      if (!std::isfinite(t.q[i]) || !std::isfinite(t.dq[i]) || !std::isfinite(t.ddq[i]))
        throw file_error(path, "row " + std::to_string(r) + ": q" + std::to_string(i + 1) + "/dq" +
                                   std::to_string(i + 1) + "/ddq" + std::to_string(i + 1) + " is not finite");
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    t.target = {tx >= 0 ? M(r, tx) : nan, ty >= 0 ? M(r, ty) : nan, tz >= 0 ? M(r, tz) : nan};
    out.push_back(t);
  }
  return out;
}

}  // namespace throwkit::trajectory
