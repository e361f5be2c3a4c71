#include "cli/parse.hpp"

#include <cctype>
#include <cmath>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/parse_number.hpp"

namespace throwkit::cli {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string strip_deg(const std::string& text, bool* had_deg) {
  *had_deg = ends_with(text, "deg");
  return *had_deg ? text.substr(0, text.size() - 3) : text;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string::size_type begin = 0;
  while (true) {
    auto end = text.find(sep, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return parts;
}

constexpr double kDegToRad = M_PI / 180.0;

// An angle typed without "deg" is radians; one beyond a full turn is almost surely degrees.
double checked_radians(const std::string& opt, const std::string& text, double x) {
  if (std::abs(x) > 2 * M_PI)
    throw usage_error(opt + ": angle '" + text + "' is beyond 2pi rad, radians without 'deg'; for degrees add 'deg' (e.g. '" +
                      text + "deg')");
  return x;
}

void check_count(const std::string& opt, size_t got, int expected) {
  if (expected >= 0 && static_cast<int>(got) != expected)
    throw usage_error(opt + ": expected " + std::to_string(expected) + " comma-separated values, got " +
                      std::to_string(got));
}

// Parses the ':'-separated parts of TEXT; for angles a trailing "deg" on the whole text applies
// to every part that carries no "deg" of its own.
std::vector<double> parse_parts(const std::string& opt, const std::string& text, bool angle) {
  bool all_deg = false;
  std::string body = angle ? strip_deg(text, &all_deg) : text;
  std::vector<double> v;
  for (auto part : split(body, ':')) {
    if (!angle) {
      v.push_back(parse_double(opt, part));
      continue;
    }
    bool own_deg = false;
    std::string number = strip_deg(part, &own_deg);
    double x = parse_double(opt, number);
    v.push_back(own_deg || all_deg ? x * kDegToRad : checked_radians(opt, part, x));
  }
  return v;
}

}  // namespace

double parse_double(const std::string& opt, const std::string& text) {
  double v = 0;
  if (!parse_finite(text, v)) throw usage_error(opt + ": '" + text + "' is not a finite number");
  return v;
}

namespace {

double angle_value(const std::string& opt, const std::string& text, bool check_turn) {
  bool deg = false;
  std::string number = strip_deg(text, &deg);
  double v = parse_double(opt, number);
  if (deg) return v * kDegToRad;
  return check_turn ? checked_radians(opt, text, v) : v;
}

}  // namespace

double parse_angle(const std::string& opt, const std::string& text) { return angle_value(opt, text, true); }

long parse_int(const std::string& opt, const std::string& text, long lo, long hi) {
  long long v = 0;
  if (!parse_integer(text, v)) throw usage_error(opt + ": '" + text + "' is not an integer");
  if (v < lo || v > hi)
    throw usage_error(opt + ": " + text + " is out of range [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "]");
  return static_cast<long>(v);
}

std::vector<double> parse_list(const std::string& opt, const std::string& text, int expected) {
  std::vector<double> values;
  for (const auto& part : split(text, ',')) values.push_back(parse_double(opt, part));
  check_count(opt, values.size(), expected);
  return values;
}

std::vector<double> parse_list_with_angles(const std::string& opt, const std::string& text, int expected,
                                           int first_angle) {
  const auto parts = split(text, ',');
  check_count(opt, parts.size(), expected);
  std::vector<double> v;
  for (size_t i = 0; i < parts.size(); ++i)
    // Not turn-checked: such lists carry angles and rates (bottle-sim --state theta, omega [rad/s]).
    v.push_back(static_cast<int>(i) >= first_angle ? angle_value(opt, parts[i], false) : parse_double(opt, parts[i]));
  return v;
}

std::vector<int> parse_joint_list(const std::string& opt, const std::string& text, int max_joint) {
  std::vector<int> joints;
  for (double j : parse_list(opt, text)) {
    if (j != std::floor(j) || j < 1 || j > max_joint)
      throw usage_error(opt + ": '" + text + "' is not a list of joint numbers 1.." + std::to_string(max_joint));
    joints.push_back(static_cast<int>(j));
  }
  return joints;
}

Range parse_range(const std::string& opt, const std::string& text, bool angle) {
  std::vector<double> v = parse_parts(opt, text, angle);
  if (v.size() != 1 && v.size() != 3) throw usage_error(opt + ": '" + text + "' is not START:STEP:STOP");
  Range r;
  if (v.size() == 1) {
    r.start = r.stop = v[0];
    return r;
  }
  r.start = v[0];
  r.step = v[1];
  r.stop = v[2];
  if (!(r.step > 0)) throw usage_error(opt + ": step must be > 0 in '" + text + "'");
  if (r.stop < r.start) throw usage_error(opt + ": STOP is below START in '" + text + "'");
  if (!(r.points() <= 1e8))
    throw usage_error(opt + ": '" + text + "' has " + format_count(r.points()) + " points, more than 100000000");
  return r;
}

std::pair<double, double> parse_interval(const std::string& opt, const std::string& text, bool angle) {
  std::vector<double> v = parse_parts(opt, text, angle);
  if (v.size() != 2) throw usage_error(opt + ": '" + text + "' is not MIN:MAX");
  if (v[1] < v[0]) throw usage_error(opt + ": MAX is below MIN in '" + text + "'");
  return {v[0], v[1]};
}

void require_angles_within(const std::string& opt, double lo, double hi, double limit) {
  constexpr double kSlack = 1e-12;  // [rad]: a grid's last point computed as start + k step
  if (lo >= -limit - kSlack && hi <= limit + kSlack) return;
  const auto deg = [](double rad) { return format_printf("%.6g", rad * 180 / M_PI) + "deg"; };
  const std::string given = lo == hi ? deg(lo) : deg(lo) + " to " + deg(hi);
  throw usage_error(opt + ": " + given + " leaves [" + deg(-limit) + ", " + deg(limit) + "]");
}

uint64_t parse_size(const std::string& opt, const std::string& text) {
  std::string number = text;
  double scale = 1;
  if (!number.empty()) {
    const auto pos = std::string("KMGT").find(static_cast<char>(std::toupper(number.back())));
    if (pos != std::string::npos) {
      scale = std::ldexp(1.0, 10 * static_cast<int>(pos + 1));
      number.pop_back();
    }
  }
  const double v = parse_double(opt, number) * scale;
  if (!(v >= 1) || v > 1.8e19) throw usage_error(opt + ": '" + text + "' is not a size of at least 1 byte");
  return static_cast<uint64_t>(v);
}

}  // namespace throwkit::cli
