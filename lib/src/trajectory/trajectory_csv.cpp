// Sampling of planned trajectories as CSV or JSON Lines.
#include "throwkit/trajectory/trajectory_csv.hpp"

#include <cmath>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/io/atomic_file.hpp"
#include "throwkit/io/row_writer.hpp"

namespace throwkit::trajectory {

void check_sample_rate(double rate) {
  if (!(rate >= kMinSampleRate && rate <= kMaxSampleRate))
    throw ValueError("rate", "sample rate must be in [" + std::to_string(static_cast<long>(kMinSampleRate)) + ", " +
                                 std::to_string(static_cast<long>(kMaxSampleRate)) + "] [Hz], got " +
                                 format_double(rate));
}

void write_trajectory_csv(const std::string& path, const std::vector<TrajectoryRecord>& records, double rate,
                          RowFormat format) {
  check_sample_rate(rate);
  const int n = records.empty() ? 7 : records.front().tr.dof();
  std::vector<std::string> columns = {"throw", "t"};
  for (const char* g : {"q", "dq", "ddq"})
    for (int i = 1; i <= n; ++i) columns.push_back(std::string(g) + std::to_string(i));
  columns.push_back("gripper");
  columns.push_back("phase");
  write_file_atomic(path, [&](const ByteSink& sink) {
    TextOut out(sink);
    RowWriter rows(out, columns, format);
    std::vector<Cell> cells(columns.size());
    for (const TrajectoryRecord& r : records) {
      const ThrowTrajectory& tr = r.tr;
      const long k_rel = std::lround(tr.t_release * rate);
      const long k_end = static_cast<long>(std::ceil(tr.t_end * rate - 1e-9));
      for (long k = 0; k <= k_end; ++k) {
        const double t = k == k_rel ? tr.t_release : static_cast<double>(k) / rate;
        const ArmState s = tr.at(t);
        size_t c = 0;
        cells[c++] = Cell::of_integer(r.row);
        cells[c++] = Cell(t);
        for (const Eigen::VectorXd* v : {&s.q, &s.dq, &s.ddq})
          for (int i = 0; i < n; ++i) cells[c++] = Cell((*v)[i]);
        const bool open = t >= tr.t_gripper - 1e-12;
        const char* phase = k == k_rel && std::abs(t - tr.t_release) < 1e-12 ? "release"
                            : t < tr.t_release                               ? "approach"
                            : t < tr.t_end                                   ? "brake"
                                                                             : "rest";
        cells[c++] = Cell::of_integer(open ? 1 : 0);
        cells[c++] = Cell::of_text(phase);
        rows.row(cells);
      }
    }
    out.flush();
  });
}

}  // namespace throwkit::trajectory
