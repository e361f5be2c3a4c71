#include "throwkit/query/target_list.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace throwkit::query {

LineKind parse_target_line(const std::string& line, Eigen::Vector3d* target, std::string* why) {
  size_t a = line.find_first_not_of(" \t\r");
  if (a == std::string::npos || line[a] == '#') return LineKind::skip;
  std::vector<double> v;
  const char* p = line.c_str() + a;
  while (*p) {
    while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
    if (!*p) break;
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(p, &end);
    if (end == p) {
      *why = "'" + std::string(p).substr(0, 20) + "' is not a number";
      return LineKind::bad;
    }
    if (!std::isfinite(x) || errno == ERANGE) {
      *why = "'" + std::string(p, static_cast<size_t>(end - p)) + "' is not a finite number";
      return LineKind::bad;
    }
    v.push_back(x);
    p = end;
    while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
    if (*p == ',') {
      ++p;
      if (!*p) {
        *why = "trailing ','";
        return LineKind::bad;
      }
    }
  }
  if (v.size() != 3) {
    *why = "expected 3 numbers (x y z), got " + std::to_string(v.size());
    return LineKind::bad;
  }
  *target = Eigen::Vector3d(v[0], v[1], v[2]);
  return LineKind::target;
}

std::vector<TargetInput> read_target_lines(std::istream& in) {
  std::vector<TargetInput> out;
  std::string line;
  for (long no = 1; std::getline(in, line); ++no) {
    TargetInput t;
    t.line = no;
    switch (parse_target_line(line, &t.target, &t.error)) {
      case LineKind::skip: continue;
      case LineKind::bad: t.target.setConstant(std::numeric_limits<double>::quiet_NaN()); break;
      case LineKind::target: break;
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace throwkit::query
