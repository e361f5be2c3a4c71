// The option groups shared by the tools (declared once: long options, parsing, help lines):
// the robot (--robot/--limits/--base/--tip), the derating (--limit-scale), --threads, and -o/--output, -q/--quiet.
#pragma once

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "cli/option_parser.hpp"
#include "throwkit/robot/limit_scale.hpp"
#include "throwkit/robot/robot.hpp"

namespace throwkit::cli {

//! --robot FILE|NAME (alias --urdf), --limits FILE|NAME, --base LINK (alias --base-link), --tip
//! LINK (alias --tip-link). Empty = the shipped default / the limits profile's link. A shipped
//! robot's name (resolve_robot) also picks its limits profile unless --limits is given.
class RobotOptions : public OptionGroup {
 public:
  std::string robot, limits, base, tip;

  std::vector<LongOption> options() const override;
  void parse(int id, const std::string& arg) override;
  //! The group's help lines (under a "Robot:" heading the tool prints).
  static void help(std::FILE* out);
  //! Loads the limits profile, then the robot's chain base -> tip (load_robot_with_profile).
  RobotSetup load() const;
  //! The robot a file was made for (robot_for_file): its recorded robot, profile and chain unless
  //! the options name others, which must then be the recorded ones (SHA-256).
  RobotSetup load_for(const std::vector<std::pair<std::string, std::string>>& meta, const std::string& file) const;
};

//! --limit-scale S: derating of every limit (throwkit/robot/limit_scale.hpp), one factor in (0, 1]
//! or per kind velocity=F,acceleration=F,jerk=F,cartesian=F; default kDefaultLimitScale (none).
class LimitScaleOption : public OptionGroup {
 public:
  LimitScale scale;

  std::vector<LongOption> options() const override;
  //! A bad value -> usage error naming --limit-scale.
  void parse(int id, const std::string& arg) override;
  static void help(std::FILE* out);
  //! `rs` with its limits scaled (scale_limits).
  RobotSetup apply(RobotSetup rs) const { return scale_limits(std::move(rs), scale); }
};

//! --threads N: worker threads, default 0 = every core (thread_count()).
class ThreadsOption : public OptionGroup {
 public:
  int threads = 0;

  std::vector<LongOption> options() const override;
  void parse(int id, const std::string& arg) override;
  static void help(std::FILE* out);
};

//! -o/--output FILE and -q/--quiet, each only when the tool has it (a help text is given).
class OutputOptions : public OptionGroup {
 public:
  //! output_help / quiet_help: the help line's description, nullptr = the tool has no such option.
  OutputOptions(const char* output_help, const char* quiet_help, std::string default_output = "");
  std::string output;  //!< "" when not given and no default
  bool quiet = false;

  std::vector<LongOption> options() const override;
  std::string shortopts() const override;
  void parse(int id, const std::string& arg) override;
  //! -o and -q lines (those the tool has), then -h and -V.
  void help(std::FILE* out) const;

 private:
  const char* output_help_;
  const char* quiet_help_;
};

}  // namespace throwkit::cli
