// hedgehog-query: the online step — verified throws into a box at each target (report ch. 2-3).
#include <getopt.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <tuple>
#include <vector>

#include "cli/streams.hpp"
#include "cli/cli.hpp"
#include "throwkit/brt/brt_file.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/hedgehog/hedgehog_file.hpp"
#include "throwkit/io/atomic_file.hpp"
#include "throwkit/io/row_writer.hpp"
#include "throwkit/core/progress.hpp"
#include "throwkit/io/sha256.hpp"
#include "throwkit/query/query_setup.hpp"
#include "throwkit/query/target_list.hpp"
#include "throwkit/query/throw_query.hpp"
#include "throwkit/query/throw_table.hpp"
#include "throwkit/query/throwset.hpp"
#include "throwkit/robot/robot_provenance.hpp"
#include "throwkit/robot/robot.hpp"

namespace {

using throwkit::usage_error;
namespace cli = throwkit::cli;
namespace q = throwkit::query;

// The choice tables of the tool's options (parsing, --help and messages from one list).
const cli::Choices<q::Method> kMethods({q::Method::expanded, q::Method::direct, q::Method::mobile}, q::method_name);
const cli::Choices<q::Matcher> kMatchers({q::Matcher::iterative, q::Matcher::sorted, q::Matcher::vectorized,
                                          q::Matcher::indexed}, q::matcher_name);
const cli::Choices<throwkit::Binning> kBinnings({throwkit::Binning::nearest, throwkit::Binning::tolerance},
                                                throwkit::binning_name);
const cli::Choices<q::Select> kSelects({q::Select::margin, q::Select::speed, q::Select::landing}, q::select_name);
const cli::Choices<q::SpeedLimits> kSpeedLimitChoices({q::SpeedLimits::stoppable, q::SpeedLimits::constant},
                                                      q::speed_limits_name);
const cli::Choices<throwkit::RowFormat> kFormats({throwkit::RowFormat::csv, throwkit::RowFormat::jsonl},
                                                 throwkit::row_format_name);

void usage(std::FILE* out, const cli::OutputOptions& std_opts) {
  std::fputs(
      "Usage: hedgehog-query --hedgehog FILE --brt FILE [--target X,Y,Z ...] [options]\n"
      "Plans throws into a box at each target (base frame, metres): matches the hedgehog with\n"
      "the BRT, turns the best candidates into exact throws (release velocity that lands on the\n"
      "target, joint velocity within the limits) and returns only throws that an independent\n"
      "re-flight (KDL kinematics, the BRT's flight model) lands within 1 mm of the target.\n"
      "Targets come from --target (repeatable), --targets FILE, or standard input: 'x y z' or\n"
      "'x,y,z' per line; blank and '#' lines are skipped; a bad line gets an 'invalid' row.\n"
      "\n"
      "      --hedgehog FILE      HEDGEHOG .tkb (fixed kind for expanded, mobile for direct/mobile)\n"
      "      --brt FILE           BRT .tkb from brt-gen\n"
      "      --target X,Y,Z       one box position [m]; repeatable\n"
      "      --targets FILE       box positions, one per line ('-' = stdin)\n"
      "      --method M           expanded (fixed-base hedgehog, report 2.2), direct (mobile\n"
      "                           hedgehog, no motion of joint 1, 2.1), mobile (mobile hedgehog,\n"
      "                           the base moves: base_x,base_y are returned) [expanded]\n"
      "      --match M            iterative (Alg. 4), sorted (Alg. 5), vectorized (3.3) or\n"
      "                           indexed (bucketed BRT index, best-first) [indexed]\n"
      "      --brt-bin RULE       nearest or tolerance: how BRT states fall into (z, pitch) cells\n"
      "                           [nearest]\n"
      "      --z-tol M            tolerance rule: |z_B + dz - Z| < M [m] [0.01]\n"
      "      --gamma-tol A        tolerance rule: |pitch - Gamma| < A; radians or 'deg' [0.2deg]\n"
      "      --tol M              distance window of the match: |dist - r| < M [m] [0.05]\n"
      "      --margin V           a BRT state matches when its speed < vmax - V [m/s] [0.1]\n"
      "      --select S           margin (largest max speed - speed), speed (lowest peak\n"
      "                           |dq_i|/dq_max_i) or landing (lowest landing speed) [margin]\n"
      "      --all                every verified throw per target, not only the best\n"
      "      --max-candidates N   candidates turned into throws per target [64; all with --all]\n"
      "      --raw                print the unrefined grid answers (status raw) with their\n"
      "                           landing error instead of exact throws\n"
      "      --speed-limits M     stoppable: only releases the arm can reach and brake from,\n"
      "                           |dq_i| <= min(dq_max_i, sqrt(2 ddq_max_i d_i)), d_i the distance\n"
      "                           to the nearer position limit (the profile's\n"
      "                           joint_acceleration_max); constant: |dq_i| <= dq_max_i, the\n"
      "                           report's model [stoppable]\n"
      "      --stoppable          accepted for old scripts: now the default\n",
      out);
  cli::RobotOptions::help(out);
  std::fputs(
      "                           [the robot, profile and chain the hedgehog was built for; given\n"
      "                           ones must be those (SHA-256 checked)]\n",
      out);
  cli::LimitScaleOption::help(out);
  std::fputs(
      "                           (the query runs at the smaller of this and the hedgehog's\n"
      "                           limit_scale, kind by kind)\n"
      "      --format F           csv or jsonl [csv]\n"
      "      --throwset FILE      also write the verified throws as a THROWSET .tkb\n"
      "      --stats              timing summary on stderr (median, p90, p99, max per reached target; batch)\n"
      "      --match-only         time the match step alone (no throws); prints the stats only\n"
      "  -v, --verbose            why each unreachable target is unreachable (stderr)\n",
      out);
  std_opts.help(out);
  std::fputs(
      "\n"
      "Output columns: target_x,target_y,target_z,status,n_candidates,q1..q7,dq1..dq7,\n"
      "release_x,release_y,release_z,vel_x,vel_y,vel_z,flight_time,land_err,margin,\n"
      "peak_dq_ratio (+ base_x,base_y for --method mobile),reason; status ok, unreachable,\n"
      "invalid, raw; reason (no comma) says why a target is not ok, with the line of a bad one.\n"
      "\n"
      "Exit status: 0 at least one target got a throw; 1 none did (rows are written either\n"
      "way); 2 bad command line; 3 bad or mismatched input file; 4 write failure.\n"
      "\n"
      "Example:\n"
      "  hedgehog-query --hedgehog hh.tkb --brt brt.tkb --target 1.2,0.4,0.0\n",
      out);
}

using Input = q::TargetInput;

void read_targets(std::istream& in, const std::string& name, std::vector<Input>& out) {
  for (const Input& t : q::read_target_lines(in)) {
    if (!t.error.empty()) std::fprintf(stderr, "hedgehog-query: %s:%ld: %s\n", name.c_str(), t.line, t.error.c_str());
    out.push_back(t);
  }
}

// The p-quantile (0 <= p < 1) of v by rank (NaN when empty).
double quantile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

int body(int argc, char** argv) {
  enum { kHh = 1000, kBrt, kTarget, kTargets, kMethod, kMatch, kBrtBin, kZTol, kGTol, kTol, kMargin, kSelect,
         kAll, kMaxCand, kRaw, kFormat, kThrowset, kStats, kMatchOnly, kStoppable, kSpeedLimits };
  cli::RobotOptions robot_opts;
  cli::LimitScaleOption scale_opt;
  cli::OutputOptions std_opts("rows to FILE instead of stdout (written atomically)", "no summary line on stderr", "-");
  cli::OptionParser args(
      "hedgehog-query",
      {{"hedgehog", required_argument, kHh},     {"brt", required_argument, kBrt},
       {"target", required_argument, kTarget},   {"targets", required_argument, kTargets},
       {"method", required_argument, kMethod},   {"match", required_argument, kMatch},
       {"brt-bin", required_argument, kBrtBin},  {"z-tol", required_argument, kZTol},
       {"gamma-tol", required_argument, kGTol},  {"tol", required_argument, kTol},
       {"margin", required_argument, kMargin},   {"select", required_argument, kSelect},
       {"all", no_argument, kAll},               {"max-candidates", required_argument, kMaxCand},
       {"raw", no_argument, kRaw},               {"format", required_argument, kFormat},
       {"throwset", required_argument, kThrowset}, {"stats", no_argument, kStats},
       {"match-only", no_argument, kMatchOnly},  {"verbose", no_argument, 'v'},
       {"stoppable", no_argument, kStoppable},   {"speed-limits", required_argument, kSpeedLimits}},
      {&robot_opts, &scale_opt, &std_opts}, [&](std::FILE* out) { usage(out, std_opts); }, "v");

  q::QueryOptions opt;
  std::string hh_path, brt_path, targets_path, throwset;
  throwkit::RowFormat format = throwkit::RowFormat::csv;
  std::vector<Input> inputs;
  bool verbose = false, stats = false, match_only = false, old_stoppable = false;
  q::SpeedLimits speeds = q::SpeedLimits::stoppable;
  int c;
  while ((c = args.next(argc, argv)) != -1) {
    const std::string& arg = args.arg();
    switch (c) {
      case kHh: hh_path = arg; break;
      case kBrt: brt_path = arg; break;
      case kTarget: {
        const auto v = cli::parse_list("--target", arg, 3);
        Input t;
        t.target = Eigen::Vector3d(v[0], v[1], v[2]);
        inputs.push_back(t);
        break;
      }
      case kTargets: targets_path = arg; break;
      case kMethod: opt.method = kMethods.parse("--method", arg); break;
      case kMatch: opt.matcher = kMatchers.parse("--match", arg); break;
      case kBrtBin: opt.brt_bin.rule = kBinnings.parse("--brt-bin", arg); break;
      case kZTol: opt.brt_bin.z_tol = cli::parse_double("--z-tol", arg); break;
      case kGTol:  // a half-width: beyond 90 degrees it would cover every pitch
        opt.brt_bin.gamma_tol = cli::parse_angle("--gamma-tol", arg);
        cli::require_angles_within("--gamma-tol", opt.brt_bin.gamma_tol, opt.brt_bin.gamma_tol, M_PI / 2);
        break;
      case kTol: opt.tol = cli::parse_double("--tol", arg); break;
      case kMargin: opt.margin = cli::parse_double("--margin", arg); break;
      case kSelect: opt.select = kSelects.parse("--select", arg); break;
      case kAll: opt.all = true; break;
      case kMaxCand: opt.max_candidates = cli::parse_int("--max-candidates", arg, 1, 1000000000L); break;
      case kRaw: opt.raw = true; break;
      case kFormat: format = kFormats.parse("--format", arg); break;
      case kThrowset: throwset = cli::output_path("--throwset", arg); break;
      case kStats: stats = true; break;
      case kMatchOnly: match_only = stats = true; break;
      case kStoppable: old_stoppable = true; break;
      case kSpeedLimits: speeds = kSpeedLimitChoices.parse("--speed-limits", arg); break;
      case 'v': verbose = true; break;
    }
  }
  if (args.done()) return 0;
  cli::no_more_arguments(argc, argv);
  const std::string& output = std_opts.output;
  const bool quiet = std_opts.quiet;
  if (hh_path.empty()) throw usage_error("missing --hedgehog FILE (see --help)");
  if (old_stoppable && !quiet)
    std::fprintf(stderr, "hedgehog-query: warning: --stoppable is now the default (--speed-limits stoppable)\n");
  if (brt_path.empty()) throw usage_error("missing --brt FILE (see --help)");
  // tol, margin and the binning tolerances are checked by ThrowQuery (ValueError -> kFlags).
  if (opt.raw && opt.method == q::Method::mobile) throw usage_error("--raw: needs --method expanded or direct");
  throwkit::require_writable_folder(output);
  if (!throwset.empty()) {
    if (throwset == "-" && output == "-") throw usage_error("--throwset -: standard output already carries the rows (use -o FILE)");
    cli::refuse_binary_to_terminal("--throwset", throwset, "a THROWSET .tkb file");
    throwkit::require_writable_folder(throwset);
  }

  // Load and cross-check the files before reading any target from stdin.
  const throwkit::MappedHedgehog hh = throwkit::map_hedgehog(hh_path);
  const throwkit::brt::BrtFile brt = throwkit::brt::read_brt(brt_path);
  // the derating: the smaller of the hedgehog's and --limit-scale's joint and Cartesian speeds
  std::string scale_warning;
  const throwkit::LimitScale limit_scale = q::run_limit_scale(hh.meta, hh_path, scale_opt.scale, &scale_warning);
  if (!scale_warning.empty() && !quiet) std::fprintf(stderr, "hedgehog-query: warning: %s\n", scale_warning.c_str());
  const throwkit::RobotSetup rs = throwkit::scale_limits(robot_opts.load_for(hh.meta, hh_path), limit_scale);
  cli::check_outputs({{"-o", output}, {"--throwset", throwset}}, {{"--hedgehog", hh_path}, {"--brt", brt_path},
                     {"--targets", targets_path}, {"--robot", rs.robot.urdf_path()}, {"--limits", rs.limits_path}});
  const q::ThrowLimits lim = q::query_limits(hh.meta, rs, speeds);
  q::ThrowQuery query(hh.view, brt, rs.robot, lim, opt);
  const int dof = query.dof();
  const bool mobile = opt.method == q::Method::mobile;

  if (!targets_path.empty()) {
    if (targets_path == "-") {
      read_targets(std::cin, "stdin", inputs);
    } else {
      std::ifstream in(targets_path);
      if (!in) throw throwkit::file_error(targets_path, "cannot open");
      read_targets(in, targets_path, inputs);
    }
  } else if (inputs.empty()) {
    read_targets(std::cin, "stdin", inputs);
  }
  if (inputs.empty()) throw usage_error("no targets (give --target X,Y,Z, --targets FILE or lines on stdin)");

  using clock = std::chrono::steady_clock;
  std::vector<q::TargetResult> results;
  std::vector<double> reached_us, all_us;
  results.reserve(inputs.size());
  throwkit::Progress progress("hedgehog-query", !quiet && throwkit::stderr_is_terminal());
  progress.start("targets", inputs.size());
  const auto batch0 = clock::now();
  for (const Input& in : inputs) {
    const auto t0 = clock::now();
    q::TargetResult r;
    if (match_only) {
      r.target = in.target;
      r.n_candidates = in.error.empty() ? static_cast<int64_t>(query.match_all(in.target).size()) : 0;
      r.status = r.n_candidates > 0 ? q::Status::ok : q::Status::unreachable;
    } else if (!in.error.empty()) {
      r.status = q::Status::invalid;
      r.target.setConstant(std::numeric_limits<double>::quiet_NaN());  // no target: empty fields
      r.reason = "line " + std::to_string(in.line) + ": " + in.error;
    } else {
      r = query.plan(in.target);
    }
    const double us = std::chrono::duration<double, std::micro>(clock::now() - t0).count();
    all_us.push_back(us);
    if (r.status == q::Status::ok || r.status == q::Status::raw) reached_us.push_back(us);
    progress.add(1);
    if (verbose && r.status != q::Status::ok && r.status != q::Status::raw && !r.reason.empty()) {
      progress.finish();  // the line, then the bar again
      std::fprintf(stderr, "hedgehog-query: target %s,%s,%s: %s: %s\n", throwkit::format_double(in.target.x()).c_str(),
                   throwkit::format_double(in.target.y()).c_str(), throwkit::format_double(in.target.z()).c_str(),
                   q::status_name(r.status), r.reason.c_str());
    }
    results.push_back(std::move(r));
  }
  progress.finish();
  const double batch_us = std::chrono::duration<double, std::micro>(clock::now() - batch0).count();

  long reached = 0, invalid = 0;
  for (const auto& r : results) {
    reached += (r.status == q::Status::ok || r.status == q::Status::raw);
    invalid += r.status == q::Status::invalid;
  }
  if (stats)
    std::fprintf(stderr,
                 "hedgehog-query: stats: %zu targets, %ld reached; median %.2f us per reached target, "
                 "median %.2f us per target, batch %.3f s = %.2f us per target; reached p90 %.2f, p99 %.2f, "
                 "max %.2f us\n",
                 results.size(), reached, quantile(reached_us, 0.5), quantile(all_us, 0.5), batch_us * 1e-6,
                 batch_us / static_cast<double>(results.size()), quantile(reached_us, 0.9), quantile(reached_us, 0.99),
                 reached_us.empty() ? NAN : *std::max_element(reached_us.begin(), reached_us.end()));
  if (match_only) return reached > 0 ? 0 : 1;

  throwkit::write_file_atomic(output, [&](const throwkit::ByteSink& sink) {
    throwkit::TextOut out(sink);
    throwkit::RowWriter rows(out, q::row_columns(dof, mobile), format);
    for (const auto& r : results) {
      if (r.throws.empty()) rows.row(q::row_cells(r, nullptr, dof, mobile));
      for (const auto& t : r.throws) rows.row(q::row_cells(r, &t, dof, mobile));
    }
    out.flush();
  });

  if (!throwset.empty()) {
    q::ThrowsetRun run = q::throwset_run_for(throwkit::robot_provenance(rs.robot, rs.limits_path), "hedgehog-query",
                                             cli::command_line(argc, argv), hh_path, brt_path, brt, lim, opt);
    run.limit_scale = limit_scale;
    q::write_throwset(throwset, run, results, dof);
  }
  if (!quiet)
    std::fprintf(stderr, "hedgehog-query: %ld of %zu targets reached%s (%ld invalid lines)\n", reached, results.size(),
                 opt.raw ? " (raw grid answers)" : ", every throw verified", invalid);
  return reached > 0 ? 0 : 1;
}

// Library quantity -> the flag that sets it, for "--tol: distance window tol must be > 0 [m], got 0".
const throwkit::cli::FieldFlags kFlags = {
    {"tol", "--tol"}, {"margin", "--margin"}, {"z_tol", "--z-tol"}, {"gamma_tol", "--gamma-tol"}};

}  // namespace

int main(int argc, char** argv) { return throwkit::cli::run_tool("hedgehog-query", argc, argv, body, kFlags); }
