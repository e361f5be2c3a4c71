// CSV sampling of planned trajectories.
#include "throwkit/trajectory/trajectory_csv.hpp"

#include <cmath>
#include <cstdio>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/io/atomic_file.hpp"

namespace throwkit::trajectory {

void write_trajectory_csv(const std::string& path, const std::vector<TrajectoryRecord>& records, double rate) {
  if (!(rate > 0) || !std::isfinite(rate)) throw ValueError("rate", "sample rate must be > 0 Hz, got " + format_double(rate));
  const int n = records.empty() ? 7 : records.front().tr.dof();
  write_file_atomic(path, [&](const ByteSink& sink) {
    TextOut out(sink);
    std::string h = "throw,t";
    for (const char* g : {"q", "dq", "ddq"})
      for (int i = 1; i <= n; ++i) h += "," + std::string(g) + std::to_string(i);
    out.text(h + ",gripper,phase\n");
    char buf[64];
    for (const TrajectoryRecord& r : records) {
      const ThrowTrajectory& tr = r.tr;
      const long k_rel = std::lround(tr.t_release * rate);
      const long k_end = static_cast<long>(std::ceil(tr.t_end * rate - 1e-9));
      for (long k = 0; k <= k_end; ++k) {
        const double t = k == k_rel ? tr.t_release : static_cast<double>(k) / rate;
        const ArmState s = tr.at(t);
        std::string line = std::to_string(r.row) + ",";
        std::snprintf(buf, sizeof buf, "%.6f", t);
        line += buf;
        for (const Eigen::VectorXd* v : {&s.q, &s.dq, &s.ddq})
          for (int i = 0; i < n; ++i) {
            line += "," + format_double((*v)[i]);
          }
        const bool open = t >= tr.t_gripper - 1e-12;
        const char* phase = k == k_rel && std::abs(t - tr.t_release) < 1e-12 ? "release"
                            : t < tr.t_release                               ? "approach"
                            : t < tr.t_end                                   ? "brake"
                                                                             : "rest";
        line += open ? ",1," : ",0,";
        line += phase;
        line += '\n';
        out.text(line);
      }
    }
    out.flush();
  });
}

}  // namespace throwkit::trajectory
