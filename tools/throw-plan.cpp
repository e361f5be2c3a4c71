// throw-plan: from box positions to throws the arm executes (docs/plan.md): the query's verified
// throws, best first, become trajectories within every limit that keep clear of the scene and
// of the arm itself; the first that passes is the plan.
#include <getopt.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "cli/scene_options.hpp"
#include "cli/streams.hpp"
#include "throwkit/brt/brt_file.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/progress.hpp"
#include "throwkit/core/thread_pool.hpp"
#include "throwkit/hedgehog/hedgehog_file.hpp"
#include "throwkit/io/atomic_file.hpp"
#include "throwkit/io/row_writer.hpp"
#include "throwkit/io/sha256.hpp"
#include "throwkit/plan/throw_plan.hpp"
#include "throwkit/query/query_setup.hpp"
#include "throwkit/query/target_list.hpp"
#include "throwkit/query/throw_query.hpp"
#include "throwkit/query/throwset.hpp"
#include "throwkit/robot/ready_pose.hpp"
#include "throwkit/robot/revolute_chain.hpp"
#include "throwkit/robot/robot_provenance.hpp"
#include "throwkit/scene/arm_shapes.hpp"
#include "throwkit/scene/motion_clearance.hpp"
#include "throwkit/scene/scene.hpp"
#include "throwkit/trajectory/trajectory_csv.hpp"
#include "throwkit/trajectory/trajectory_file.hpp"

namespace {

using throwkit::usage_error;
namespace cli = throwkit::cli;
namespace pl = throwkit::plan;
namespace q = throwkit::query;
namespace sc = throwkit::scene;
namespace tj = throwkit::trajectory;

const cli::Choices<pl::Select> kSelects({pl::Select::first, pl::Select::duration}, pl::select_name);
using ReleaseAccel = pl::ThrowPlanOptions::ReleaseAccel;
const cli::Choices<ReleaseAccel> kReleaseAccels({ReleaseAccel::condition, ReleaseAccel::full, ReleaseAccel::off},
                                                pl::release_accel_name);
const cli::Choices<q::SpeedLimits> kSpeedLimits({q::SpeedLimits::stoppable, q::SpeedLimits::constant},
                                                q::speed_limits_name);

// Defaults shown in --help come from the same values the code uses.
const pl::ThrowPlanOptions kDefaults;

void usage(std::FILE* out, const cli::OutputOptions& std_opts, const cli::SceneOptions& scene_opts) {
  std::fputs(
      "Usage: throw-plan --hedgehog FILE --brt FILE [--target X,Y,Z ...] [options]\n"
      "Plans, for each box position, a throw the arm executes: the query's verified throws (the\n"
      "release state lands the ball in the box), best first, become trajectories from the start\n"
      "pose through the release state and back to rest within every joint and Cartesian limit;\n"
      "a throw is kept only when the arm keeps its clearance from the mount, the ground, the box,\n"
      "the obstacles and itself along the whole motion, the freed ball does not drift into the\n"
      "palm, and the flying ball keeps its clearance from the braking arm. Targets come from\n"
      "--target (repeatable), --targets FILE or standard input ('x y z' or 'x,y,z' a line).\n"
      "\n"
      "      --hedgehog FILE      HEDGEHOG .tkb (fixed kind, from hedgehog-build)\n"
      "      --brt FILE           BRT .tkb from brt-gen\n"
      "      --target X,Y,Z       one box position [m]; repeatable\n"
      "      --targets FILE       box positions, one per line ('-' = stdin)\n",
      out);
  std::fprintf(out,
      "      --max-candidates N   trajectory attempts per target, in the query's order [%d]\n"
      "      --select S           first (the first throw that passes) or duration (the shortest\n"
      "                           approach among the first --keep that pass) [first]\n"
      "      --keep K             with --select duration [%d]\n"
      "      --speed-limits M     release speeds: stoppable (the arm can reach and brake from\n"
      "                           them) or constant (the report's model) [stoppable]\n"
      "      --release-accel M    the release joint acceleration (docs/plan.md): condition (the\n"
      "                           hand falls back from the ball at the release), full (also one\n"
      "                           that brings a release state's own tip acceleration within the\n"
      "                           Cartesian limits; such states are tried last) or off (zero)\n"
      "                           [%s]\n"
      "      --start LIST         start configuration, at rest [rad] [the ready pose\n"
      "                           0,-pi/4,0,-3pi/4,0,pi/2,pi/4 for 7 joints]\n"
      "      --radius R           ball radius [m] [%g]\n",
      kDefaults.max_candidates, kDefaults.keep, pl::release_accel_name(kDefaults.release_accel), kDefaults.ball_radius);
  std::fputs("\nScene (docs/robot.md):\n", out);
  scene_opts.help(out);
  std::fputs("\nRobot:\n", out);
  cli::RobotOptions::help(out);
  std::fputs("                           [the robot, profile and chain the hedgehog was built for]\n", out);
  cli::LimitScaleOption::help(out);
  std::fputs(
      "                           (the plan runs at the smaller of this and the hedgehog's\n"
      "                           limit_scale, kind by kind)\n"
      "\nOutput:\n"
      "      --throwset FILE      the planned release states (last joint as rolled, with ddq) as a\n"
      "                           THROWSET\n"
      "      --samples FILE       1 kHz samples of every planned throw (throw-traj's columns)\n"
      "      --rows FILE          the rows to FILE (written atomically) instead of stdout\n"
      "      --format F           rows and samples as csv or jsonl [csv]\n",
      out);
  cli::ThreadsOption::help(out);
  std_opts.help(out);
  std::fputs(
      "\n"
      "Rows: target_x,target_y,target_z,status,reason,n_tried,rank,q1..,dq1..,ddq1..,t_release,\n"
      "approach,braking,clearance,ball_clearance; status ok, unreachable (no throw reaches the box),\n"
      "infeasible (throws reach it, none executes: reason names what refused most), invalid.\n"
      "\n"
      "Exit status: 0 at least one target planned; 1 none (rows still written, no -o file);\n"
      "2 bad command line; 3 bad or mismatched input file; 4 write failure.\n"
      "\n"
      "Example:\n"
      "  throw-plan --hedgehog hh.tkb --brt brt.tkb --target 1.2,0.4,0 -o plan.tkb\n",
      out);
}

std::vector<std::string> row_columns(int n) {
  std::vector<std::string> c = {"target_x", "target_y", "target_z", "status", "reason", "n_tried", "rank"};
  for (const char* g : {"q", "dq", "ddq"})
    for (int i = 1; i <= n; ++i) c.push_back(g + std::to_string(i));
  for (const char* x : {"t_release", "approach", "braking", "clearance", "ball_clearance"}) c.push_back(x);
  return c;
}

std::vector<throwkit::Cell> row_cells(const q::TargetInput& in, const pl::TargetPlan& p, int n) {
  using throwkit::Cell;
  std::vector<Cell> c;
  const bool bad_line = !in.error.empty();
  for (int a = 0; a < 3; ++a) c.push_back(bad_line ? Cell() : Cell(p.target(a)));
  c.push_back(Cell::of_text(pl::plan_status_name(p.status)));
  c.push_back(Cell::of_text(p.reason));
  c.push_back(Cell::of_integer(p.n_tried));
  c.push_back(p.rank >= 0 ? Cell::of_integer(p.rank) : Cell());
  const pl::PlannedThrow* t = p.planned.empty() ? nullptr : &p.planned.front();
  for (const Eigen::VectorXd* v : {t ? &t->q_r : nullptr, t ? &t->dq_r : nullptr, t ? &t->ddq_r : nullptr})
    for (int i = 0; i < n; ++i) c.push_back(v ? Cell((*v)(i)) : Cell());
  if (t) {
    for (const double x : {t->tr.t_release, t->tr.approach(), t->tr.braking(), t->min_clearance, t->ball_clearance})
      c.push_back(x);
  } else {
    for (int k = 0; k < 5; ++k) c.push_back(Cell());
  }
  return c;
}

int body(int argc, char** argv) {
  enum { kHh = 1000, kBrt, kTarget, kTargets, kMaxCand, kSelect, kKeep, kSpeeds, kStart, kRadius, kThrowset,
         kSamples, kPlan, kFormat, kReleaseAccel };
  cli::RobotOptions robot_opts;
  cli::LimitScaleOption scale_opt;
  cli::ThreadsOption threads_opt;
  cli::SceneOptions scene_opts(true);
  cli::OutputOptions std_opts("the planned trajectories as a TRAJECTORY .tkb, the scene recorded:\n"
                              "                           throw-sim -i FILE needs nothing else [none]",
                              "no summary or progress on stderr");
  cli::OptionParser args(
      "throw-plan",
      {{"hedgehog", required_argument, kHh},       {"brt", required_argument, kBrt},
       {"target", required_argument, kTarget},     {"targets", required_argument, kTargets},
       {"max-candidates", required_argument, kMaxCand}, {"select", required_argument, kSelect},
       {"keep", required_argument, kKeep},         {"speed-limits", required_argument, kSpeeds},
       {"start", required_argument, kStart},       {"radius", required_argument, kRadius},
       {"throwset", required_argument, kThrowset}, {"samples", required_argument, kSamples},
       {"rows", required_argument, kPlan},         {"format", required_argument, kFormat},
       {"release-accel", required_argument, kReleaseAccel}},
      {&robot_opts, &scale_opt, &scene_opts, &threads_opt, &std_opts}, [&](std::FILE* out) { usage(out, std_opts, scene_opts); });

  pl::ThrowPlanOptions opt;
  std::string hh_path, brt_path, targets_path, throwset, samples, rows_path = "-", start_text;
  throwkit::RowFormat format = throwkit::RowFormat::csv;
  q::SpeedLimits speeds = q::SpeedLimits::stoppable;
  std::vector<q::TargetInput> inputs;
  int c;
  while ((c = args.next(argc, argv)) != -1) {
    const std::string& arg = args.arg();
    switch (c) {
      case kHh: hh_path = arg; break;
      case kBrt: brt_path = arg; break;
      case kTarget: {
        const auto v = cli::parse_list("--target", arg, 3);
        q::TargetInput t;
        t.target = Eigen::Vector3d(v[0], v[1], v[2]);
        if (t.target.cwiseAbs().maxCoeff() > 1000) throw usage_error("--target: a coordinate beyond 1 km: " + arg);
        inputs.push_back(t);
        break;
      }
      case kTargets: targets_path = arg; break;
      case kMaxCand: opt.max_candidates = static_cast<int>(cli::parse_int("--max-candidates", arg, 1, 100000)); break;
      case kSelect: opt.select = kSelects.parse("--select", arg); break;
      case kKeep: opt.keep = static_cast<int>(cli::parse_int("--keep", arg, 1, 100000)); break;
      case kReleaseAccel: opt.release_accel = kReleaseAccels.parse("--release-accel", arg); break;
      case kSpeeds: speeds = kSpeedLimits.parse("--speed-limits", arg); break;
      case kStart: start_text = arg; break;
      case kRadius:
        opt.ball_radius = cli::parse_double("--radius", arg);
        if (!(opt.ball_radius >= 0.005 && opt.ball_radius <= 0.035))
          throw usage_error("--radius: ball radius must be in [0.005, 0.035] m (it must fit the open hand), got " + arg);
        break;
      case kThrowset: throwset = cli::output_path("--throwset", arg); break;
      case kSamples: samples = cli::output_path("--samples", arg); break;
      case kPlan: rows_path = cli::output_path("--rows", arg); break;
      case kFormat: format = cli::row_formats().parse("--format", arg); break;
    }
  }
  if (args.done()) return 0;
  cli::no_more_arguments(argc, argv);
  const std::string& plan_path = std_opts.output;
  const std::string& output = rows_path;
  const bool quiet = std_opts.quiet;
  if (hh_path.empty()) throw usage_error("missing --hedgehog FILE (see --help)");
  if (brt_path.empty()) throw usage_error("missing --brt FILE (see --help)");
  sc::Scene scene = scene_opts.scene();
  opt.scene_checks = scene_opts.enabled;
  const std::string& scene_path = scene_opts.scene_file;
  const double link_radius = scene_opts.link_radius;
  for (const auto& [flag, path] : {std::pair<const char*, const std::string*>{"-o", &output}, {"--throwset", &throwset},
                                   {"--samples", &samples}, {"-o", &plan_path}})
    if (!path->empty()) throwkit::require_writable_folder(*path);
  cli::refuse_binary_to_terminal("-o", plan_path, "a TRAJECTORY .tkb file");
  cli::refuse_binary_to_terminal("--throwset", throwset, "a THROWSET .tkb file");

  const throwkit::MappedHedgehog hh = throwkit::map_hedgehog(hh_path);
  const throwkit::brt::BrtFile brt = throwkit::brt::read_brt(brt_path);
  // the derating: the smaller of the hedgehog's and --limit-scale's, for the query and the trajectories
  std::string scale_warning;
  const throwkit::LimitScale limit_scale = q::run_limit_scale(hh.meta, hh_path, scale_opt.scale, &scale_warning);
  if (!scale_warning.empty() && !quiet) std::fprintf(stderr, "throw-plan: warning: %s\n", scale_warning.c_str());
  const throwkit::RobotSetup rs = throwkit::scale_limits(robot_opts.load_for(hh.meta, hh_path), limit_scale);
  const throwkit::RobotModel& robot = rs.robot;
  cli::check_outputs({{"--rows", output}, {"--throwset", throwset}, {"--samples", samples}, {"-o", plan_path}},
                     {{"--hedgehog", hh_path}, {"--brt", brt_path}, {"--targets", targets_path}, {"--scene", scene_path},
                      {"--robot", robot.urdf_path()}, {"--limits", rs.limits_path}});
  // a hedgehog built around another mount: its configurations were checked against that one; every
  // trajectory is checked against this run's scene anyway
  for (const auto& [k, v] : hh.meta)
    if (k == "mount" || k == "mount_size") {
      const std::string mine = k == "mount" ? sc::mount_kind_name(scene.mount.kind)
                                            : throwkit::format_double(scene.mount.size.x()) + "," +
                                                  throwkit::format_double(scene.mount.size.y());
      if (v != mine && !quiet)
        std::fprintf(stderr, "throw-plan: note: %s was built around the %s %s, this run plans around %s (every trajectory is checked against this run's)\n",
                     hh_path.c_str(), k.c_str(), v.c_str(), mine.c_str());
    }
  const int n = robot.dof();
  Eigen::VectorXd start = throwkit::ready_pose(robot);
  if (!start_text.empty()) {
    const std::vector<double> v = cli::parse_list("--start", start_text, n);
    start = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
  }

  if (!targets_path.empty()) {
    if (targets_path == "-") {
      inputs = [&] { auto v = q::read_target_lines(std::cin); v.insert(v.begin(), inputs.begin(), inputs.end()); return v; }();
    } else {
      std::ifstream in(targets_path);
      if (!in) throw throwkit::file_error(targets_path, "cannot open");
      auto v = q::read_target_lines(in);
      inputs.insert(inputs.end(), v.begin(), v.end());
    }
  } else if (inputs.empty()) {
    if (!quiet && isatty(0)) std::fprintf(stderr, "throw-plan: reading targets from standard input (one 'x y z' a line)\n");
    inputs = q::read_target_lines(std::cin);
  }
  if (inputs.empty()) throw usage_error("no targets (give --target X,Y,Z, --targets FILE or lines on stdin)");
  for (const q::TargetInput& in : inputs)
    if (!in.error.empty() && !quiet)
      std::fprintf(stderr, "throw-plan: %s:%ld: %s\n", targets_path.empty() ? "stdin" : targets_path.c_str(), in.line,
                   in.error.c_str());

  // the scene: the ground below the lowest box of the run unless given
  double lowest = 0;
  for (const q::TargetInput& in : inputs)
    if (in.error.empty() && std::isfinite(in.target.z())) lowest = std::min(lowest, in.target.z());
  const double ground_z = sc::run_ground_z(scene, lowest);
  sc::check_scene(scene, ground_z);

  // the arm: limits, planner, shapes; the start must be inside the limits and clear of the scene
  const tj::ArmLimits arm = tj::ArmLimits::from(robot, rs.profile);
  tj::PlanOptions popt;
  popt.time_grid = 1e-3;
  const throwkit::RevoluteChain chain = throwkit::RevoluteChain::from_kdl(robot.chain());
  const tj::Planner planner(chain, arm, popt);
  const std::vector<sc::NamedCapsule> given = scene_opts.collision_shapes();
  const sc::ClearanceChecker checker =
      sc::ClearanceChecker::for_arm(robot, link_radius, opt.ball_radius, given, start, scene.clearance, arm.ddq_max);
  if (checker.shapes().source() == sc::ShapeSource::link_segments && !quiet)
    std::fprintf(stderr, "throw-plan: warning: %s has no collision shapes: capsules of radius %g m along its links\n",
                 robot.urdf_path().c_str(), link_radius);
  sc::require_clear_start(checker, start, sc::mount_and_ground(scene, ground_z));
  opt.gravity = brt.gravity;

  const q::ThrowLimits lim = q::query_limits(hh.meta, rs, speeds);
  q::QueryOptions qopt;
  qopt.all = true;  // every cell matched: the best 64 candidates by raw margin, then ranked (docs/plan.md)
  qopt.max_candidates = std::max<int64_t>(64, 4 * static_cast<int64_t>(opt.max_candidates));
  const int threads = std::min<int>(throwkit::thread_count(threads_opt.threads), static_cast<int>(inputs.size()));
  std::vector<q::ThrowQuery> queries;
  std::vector<pl::ThrowPlanner> planners;
  queries.reserve(static_cast<size_t>(threads));
  for (int k = 0; k < threads; ++k) queries.emplace_back(hh.view, brt, robot, lim, qopt);
  for (int k = 0; k < threads; ++k)
    planners.emplace_back(queries[static_cast<size_t>(k)], planner, chain, checker, scene, ground_z, start, opt);

  std::vector<pl::TargetPlan> plans(inputs.size());
  throwkit::Progress progress("throw-plan", !quiet && throwkit::stderr_is_terminal());
  progress.start("targets", inputs.size());
  std::mutex progress_mutex;
  throwkit::parallel_for(static_cast<int64_t>(inputs.size()), threads, [&](int64_t i, int worker) {
    const q::TargetInput& in = inputs[static_cast<size_t>(i)];
    pl::TargetPlan& p = plans[static_cast<size_t>(i)];
    if (!in.error.empty()) {
      p.status = pl::PlanStatus::invalid;
      p.reason = pl::cell_text("line " + std::to_string(in.line) + ": " + in.error);
    } else {
      p = planners[static_cast<size_t>(worker)].plan(in.target);
    }
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress.add(1);
  });
  progress.finish();

  long ok = 0, counts[4] = {0, 0, 0, 0};
  std::array<long, pl::kRefusals> refused{};
  long tried = 0;
  for (const pl::TargetPlan& p : plans) {
    ok += p.status == pl::PlanStatus::ok;
    ++counts[static_cast<int>(p.status)];
    tried += p.n_tried;
    for (int k = 0; k < pl::kRefusals; ++k) refused[static_cast<size_t>(k)] += p.refused[static_cast<size_t>(k)];
  }

  throwkit::write_file_atomic(output, [&](const throwkit::ByteSink& sink) {
    throwkit::TextOut out(sink);
    throwkit::RowWriter rows(out, row_columns(n), format);
    for (size_t i = 0; i < plans.size(); ++i) rows.row(row_cells(inputs[i], plans[i], n));
    out.flush();
  });

  std::vector<tj::TrajectoryRecord> recs;
  std::vector<q::TargetResult> releases;
  for (size_t i = 0; i < plans.size(); ++i) {
    if (plans[i].status != pl::PlanStatus::ok) continue;
    const pl::PlannedThrow& t = plans[i].planned.front();
    tj::TrajectoryRecord rec;
    rec.row = static_cast<long>(i);
    rec.start = start;
    rec.q_r = t.q_r;
    rec.dq_r = t.dq_r;
    rec.ddq_r = t.ddq_r;
    rec.target = plans[i].target;
    rec.tr = t.tr;
    recs.push_back(std::move(rec));
    q::TargetResult r;
    r.target = plans[i].target;
    r.status = q::Status::ok;
    q::QueryThrow thr = t.release;
    thr.q = t.q_r;
    thr.ddq = t.ddq_r;
    r.throws.push_back(thr);
    releases.push_back(std::move(r));
  }
  if (!recs.empty()) {
    if (!plan_path.empty()) {
      tj::TrajectoryMeta m = tj::trajectory_meta_for(robot, rs.limits_path, "throw-plan", cli::command_line(argc, argv));
      m.rate = 1000;
      m.cartesian = true;
      m.limit_scale = limit_scale;
      m.scene = sc::SceneRecord{scene, ground_z, scene_opts.collision_file,
                                given.empty() ? "" : throwkit::sha256_file_hex(scene_opts.collision_file)};
      tj::make_trajectory_writer(recs, m).write(plan_path);
    }
    if (!samples.empty()) tj::write_trajectory_csv(samples, recs, 1000, format);
    if (!throwset.empty()) {
      q::ThrowsetRun run = q::throwset_run_for(throwkit::robot_provenance(robot, rs.limits_path), "throw-plan",
                                                     cli::command_line(argc, argv), hh_path, brt_path, brt, lim, qopt);
      run.limit_scale = limit_scale;
      q::write_throwset(throwset, run, releases, n);
    }
  }
  if (!quiet) {
    std::string why;
    for (int k = 0; k < pl::kRefusals; ++k)
      why += std::string(k ? ", " : "") + pl::refusal_name(static_cast<pl::Refusal>(k)) + " " +
             std::to_string(refused[static_cast<size_t>(k)]);
    std::fprintf(stderr,
                 "throw-plan: %ld of %zu targets planned (%ld unreachable, %ld infeasible, %ld invalid); %ld "
                 "trajectories tried, refused: %s%s\n",
                 ok, plans.size(), counts[1], counts[2], counts[3], tried, why.c_str(),
                 ok == 0 && !plan_path.empty() ? "; no -o file written" : "");
  }
  return ok > 0 ? 0 : 1;
}

// Library quantity -> the flag that sets it.
const throwkit::cli::FieldFlags kFlags = {
    {"mount_size", "--pedestal-size"}, {"box_size", "--box-size"}, {"box_wall", "--box-wall"},
    {"box_floor", "--box-floor"},      {"ground_z", "--ground-z"}, {"clearance", "--clearance"},
    {"obstacle", "--scene"},           {"start_clearance", "--start"}};

}  // namespace

int main(int argc, char** argv) { return throwkit::cli::run_tool("throw-plan", argc, argv, body, kFlags); }
