// Strict parsers of command-line values: finite numbers, angles, integers, lists, ranges,
// intervals and sizes. Every failure is a one-line usage_error (exit 2) naming the option.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "throwkit/core/grid_axis.hpp"

namespace throwkit::cli {

using throwkit::Range;

//! Strict finite double; throws usage_error "OPT: 'TEXT' is not a finite number".
double parse_double(const std::string& opt, const std::string& text);
//! Angle in radians; a trailing "deg" means degrees ("45deg", "-90deg"); plain numbers are radians.
double parse_angle(const std::string& opt, const std::string& text);
//! Strict integer in [lo, hi].
long parse_int(const std::string& opt, const std::string& text, long lo, long hi);
//! Comma-separated finite doubles; when expected >= 0 the count must match.
std::vector<double> parse_list(const std::string& opt, const std::string& text, int expected = -1);
//! Comma-separated values of which those from index first_angle on are angles (parse_angle).
std::vector<double> parse_list_with_angles(const std::string& opt, const std::string& text, int expected,
                                           int first_angle);
//! Comma-separated joint numbers (1-based integers in [1, max_joint]).
std::vector<int> parse_joint_list(const std::string& opt, const std::string& text, int max_joint);

//! Parses START:STEP:STOP (each may carry "deg" when angle is true, e.g. "-90:15:90deg" where
//! a trailing "deg" applies to all three). Errors: step <= 0, stop < start, non-finite values.
Range parse_range(const std::string& opt, const std::string& text, bool angle = false);

//! Closed interval MIN:MAX (MIN <= MAX). With angle, "deg" may follow each part or the whole
//! text (then it applies to the parts without a unit of their own).
std::pair<double, double> parse_interval(const std::string& opt, const std::string& text, bool angle = false);

//! Physically meaningful directions only: throws usage_error when the angles [lo, hi] [rad] leave
//! [-limit, limit] (yaw: pi, pitch: pi/2); the message gives every angle in degrees:
//! "--gamma: 100deg to 200deg leaves [-90deg, 90deg]" (one angle when lo == hi).
void require_angles_within(const std::string& opt, double lo, double hi, double limit);

//! Bytes with an optional binary suffix K, M, G or T ("4G" = 4 * 2^30); at least 1 byte.
uint64_t parse_size(const std::string& opt, const std::string& text);

}  // namespace throwkit::cli
