// Box positions given as text, one per line: "x y z" or "x,y,z" [m], base frame. Blank lines
// and lines starting with '#' are skipped.
#pragma once

#include <istream>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace throwkit::query {

enum class LineKind { target, skip, bad };

//! Parses one line. For `bad`, *why says what is wrong ("expected 3 numbers, got 2").
LineKind parse_target_line(const std::string& line, Eigen::Vector3d* target, std::string* why);

//! A target as given: from a line of a file (line > 0) or the command line (line 0).
struct TargetInput {
  Eigen::Vector3d target = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  long line = 0;
  std::string error;  //!< non-empty: a bad line (target NaN)
};

//! Every target line of `in` (skipped lines left out, bad ones kept with their error).
std::vector<TargetInput> read_target_lines(std::istream& in);

}  // namespace throwkit::query
