#include "throwkit/query/throw_table.hpp"

#include <cmath>

#include "throwkit/core/format.hpp"

namespace throwkit::query {

namespace {

void add_joint_columns(std::vector<std::string>& c, int dof) {
  for (int i = 1; i <= dof; ++i) c.push_back("q" + std::to_string(i));
  for (int i = 1; i <= dof; ++i) c.push_back("dq" + std::to_string(i));
}

// Numbers of a throw after n_candidates, in row_columns order.
std::vector<double> throw_numbers(const QueryThrow& t, bool mobile) {
  std::vector<double> v(t.q.data(), t.q.data() + t.q.size());
  v.insert(v.end(), t.dq.data(), t.dq.data() + t.dq.size());
  for (int k = 0; k < 3; ++k) v.push_back(t.release(k));
  for (int k = 0; k < 3; ++k) v.push_back(t.velocity(k));
  v.insert(v.end(), {t.flight_time, t.land_err, t.margin, t.peak_dq_ratio});
  if (mobile) v.insert(v.end(), {t.base.x(), t.base.y()});
  return v;
}

}  // namespace

std::vector<std::string> row_columns(int dof, bool mobile) {
  std::vector<std::string> c = {"target_x", "target_y", "target_z", "status", "n_candidates"};
  add_joint_columns(c, dof);
  for (const char* s : {"release_x", "release_y", "release_z", "vel_x", "vel_y", "vel_z", "flight_time", "land_err",
                        "margin", "peak_dq_ratio"})
    c.push_back(s);
  if (mobile) c.insert(c.end(), {"base_x", "base_y"});
  c.push_back("reason");  // why not ok (comma-free), empty for a throw
  return c;
}

std::vector<Cell> row_cells(const TargetResult& r, const QueryThrow* t, int dof, bool mobile) {
  std::vector<Cell> f;
  for (int k = 0; k < 3; ++k) f.push_back(std::isfinite(r.target(k)) ? Cell(r.target(k)) : Cell());
  f.push_back(Cell::of_text(status_name(r.status)));
  f.push_back(r.status == Status::invalid ? Cell() : Cell::of_integer(r.n_candidates));
  const size_t rest = row_columns(dof, mobile).size() - f.size() - 1;
  if (!t) {
    f.resize(f.size() + rest);
    f.push_back(r.reason.empty() ? Cell() : Cell::of_reason(r.reason));
    return f;
  }
  for (double v : throw_numbers(*t, mobile)) f.emplace_back(v);
  f.emplace_back();
  return f;
}

std::vector<std::string> throwset_columns(int dof, bool mobile, bool without_ddq) {
  std::vector<std::string> c = {"target_index"};
  for (const auto& s : row_columns(dof, mobile))
    if (s != "status" && s != "reason") c.push_back(s);
  c.insert(c.end(), {"landing_speed", "max_speed", "slot", "brt_row"});
  if (!without_ddq)
    for (int i = 1; i <= dof; ++i) c.push_back("ddq" + std::to_string(i));
  return c;
}

void append_throwset_row(std::vector<double>& table, long target_index, const TargetResult& r, const QueryThrow& t,
                         bool mobile) {
  table.push_back(static_cast<double>(target_index));
  for (int k = 0; k < 3; ++k) table.push_back(r.target(k));
  table.push_back(static_cast<double>(r.n_candidates));
  for (double v : throw_numbers(t, mobile)) table.push_back(v);
  table.insert(table.end(), {t.landing_speed, t.max_speed, static_cast<double>(t.slot), static_cast<double>(t.brt_row)});
  for (Eigen::Index i = 0; i < t.dq.size(); ++i) table.push_back(t.ddq.size() == t.dq.size() ? t.ddq[i] : 0.0);
}

}  // namespace throwkit::query
