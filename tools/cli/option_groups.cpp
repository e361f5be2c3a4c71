#include "cli/option_groups.hpp"

#include <filesystem>

#include "cli/parse.hpp"
#include "cli/streams.hpp"
#include "throwkit/core/thread_pool.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/robot/robot_provenance.hpp"

namespace throwkit::cli {

namespace {

enum : int {
  kRobot = OptionGroup::kGroupIds, kLimits, kBase, kTip,  // RobotOptions
  kThreads = OptionGroup::kGroupIds + 0x100,              // ThreadsOption
  kLimitScale = OptionGroup::kGroupIds + 0x300,           // LimitScaleOption
};

// One help line: the option text in a column of 27, then its description.
void line(std::FILE* out, const char* option, const char* what) {
  std::fprintf(out, "%-27s%s\n", option, what);
}

}  // namespace

std::vector<LongOption> RobotOptions::options() const {
  return {{"robot", required_argument, kRobot}, {"urdf", required_argument, kRobot},
          {"limits", required_argument, kLimits},
          {"base", required_argument, kBase},   {"base-link", required_argument, kBase},
          {"tip", required_argument, kTip},     {"tip-link", required_argument, kTip}};
}

void RobotOptions::parse(int id, const std::string& arg) {
  switch (id) {
    case kRobot: robot = arg; break;
    case kLimits: limits = arg; break;
    case kBase: base = arg; break;
    case kTip: tip = arg; break;
  }
}

void RobotOptions::help(std::FILE* out) {
  line(out, "      --robot FILE|NAME", "robot model, URDF (alias --urdf), or a shipped robot's name");
  line(out, "", "(panda, fr3: also picks its limits profile) [panda]");
  line(out, "      --limits FILE|NAME", "limits profile, or a shipped robot's name [a named robot's; panda]");
  line(out, "      --base LINK", "chain base link (alias --base-link) [the profile's base_link]");
  line(out, "      --tip LINK", "chain tip link (alias --tip-link) [the profile's tip_link]");
}

namespace {

// --robot and --limits as paths: a shipped robot's name also picks its profile. A bare word that
// is neither a file nor a shipped robot: say which names exist.
std::pair<std::string, std::string> robot_paths(const std::string& robot, const std::string& limits) {
  const std::string urdf = resolve_robot(robot);
  const bool named = urdf != robot;
  if (!named && !robot.empty() && robot.find_first_of("/.") == std::string::npos &&
      !std::filesystem::exists(robot)) {
    std::string known;
    for (const std::string& name : shipped_robots()) known += (known.empty() ? "" : ", ") + name;
    throw file_error(robot, "no such file, nor a shipped robot (" + known + ")");
  }
  return {urdf, limits.empty() && named ? resolve_limits(robot) : resolve_limits(limits)};
}

}  // namespace

RobotSetup RobotOptions::load_for(const std::vector<std::pair<std::string, std::string>>& meta,
                                  const std::string& file) const {
  const auto [urdf, profile] = robot_paths(robot, limits);
  return robot_for_file(meta, file, urdf, profile, base, tip);
}

RobotSetup RobotOptions::load() const {
  const auto [urdf, profile] = robot_paths(robot, limits);
  try {
    return load_robot_with_profile(urdf, profile, base, tip);
  } catch (const ValueError& e) {
    if (e.field() != "chain_ends") throw;
    throw usage_error("no --base/--tip given and the limits profile " +
                      (profile.empty() ? default_limits_profile() : profile) + " names none");
  }
}

std::vector<LongOption> LimitScaleOption::options() const { return {{"limit-scale", required_argument, kLimitScale}}; }

void LimitScaleOption::parse(int id, const std::string& arg) {
  if (id != kLimitScale) return;
  try {
    scale = parse_limit_scale(arg);
  } catch (const ValueError& e) {
    throw usage_error(std::string("--limit-scale: ") + e.what());
  }
}

void LimitScaleOption::help(std::FILE* out) {
  const std::string dflt = "[" + LimitScale{}.text() + ": every limit at 100 %]";
  line(out, "      --limit-scale S", "derate the limits (docs/robot.md): one factor F in (0, 1] for");
  line(out, "", "joint speeds, accelerations, jerks and the Cartesian limits,");
  line(out, "", "or per kind velocity=F,acceleration=F,jerk=F,cartesian=F");
  line(out, "", "(cartesian: the Cartesian limits only, on top of their kind's)");
  line(out, "", dflt.c_str());
}

std::vector<LongOption> ThreadsOption::options() const { return {{"threads", required_argument, kThreads}}; }

void ThreadsOption::parse(int id, const std::string& arg) {
  if (id == kThreads) threads = static_cast<int>(parse_int("--threads", arg, 1, 1024));
}

void ThreadsOption::help(std::FILE* out) {
  line(out, "      --threads N", "worker threads; results are the same for any N [all cores]");
}

OutputOptions::OutputOptions(const char* output_help, const char* quiet_help, std::string default_output)
    : output(std::move(default_output)), output_help_(output_help), quiet_help_(quiet_help) {}

std::vector<LongOption> OutputOptions::options() const {
  std::vector<LongOption> o;
  if (output_help_) o.push_back({"output", required_argument, 'o'});
  if (quiet_help_) o.push_back({"quiet", no_argument, 'q'});
  return o;
}

std::string OutputOptions::shortopts() const {
  return std::string(output_help_ ? "o:" : "") + (quiet_help_ ? "q" : "");
}

void OutputOptions::parse(int id, const std::string& arg) {
  if (id == 'o') output = output_path("-o", arg);
  if (id == 'q') quiet = true;
}

void OutputOptions::help(std::FILE* out) const {
  if (output_help_) line(out, "  -o, --output FILE", output_help_);
  if (quiet_help_) line(out, "  -q, --quiet", quiet_help_);
  print_help_version_lines(out);
}

}  // namespace throwkit::cli
