// throw-traj: from rest to the release state exactly at t_release, then braking to rest, within
// every joint and Cartesian limit of the arm (docs/trajectory.md), into a TRAJECTORY .tkb / CSV.
#include <getopt.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli/streams.hpp"
#include "cli/cli.hpp"
#include "cli/scene_options.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/progress.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/io/atomic_file.hpp"
#include "throwkit/io/tkb.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/io/sha256.hpp"
#include "throwkit/plan/throw_plan.hpp"
#include "throwkit/scene/arm_shapes.hpp"
#include "throwkit/scene/motion_clearance.hpp"
#include "throwkit/scene/scene.hpp"
#include "throwkit/robot/ready_pose.hpp"
#include "throwkit/robot/revolute_chain.hpp"
#include "throwkit/robot/robot.hpp"
#include "throwkit/trajectory/throw_selection.hpp"
#include "throwkit/trajectory/hand_roll.hpp"
#include "throwkit/trajectory/throw_trajectory.hpp"
#include "throwkit/trajectory/release_input.hpp"
#include "throwkit/trajectory/trajectory_csv.hpp"
#include "throwkit/trajectory/trajectory_file.hpp"

namespace {

using throwkit::Error;
using throwkit::Exit;
using throwkit::usage_error;
namespace cli = throwkit::cli;
namespace tj = throwkit::trajectory;

void usage(std::FILE* out, const cli::OutputOptions& std_opts, const cli::SceneOptions& scene_opts) {
  std::fputs(
      "Usage: throw-traj (-i FILE [--row K] | --q LIST --dq LIST [--ddq LIST]) [-o FILE] [options]\n"
      "Plans, for each release state, a trajectory from a start configuration at rest to the\n"
      "release state (q, dq, ddq) exactly at the release instant, then braking to rest, within the\n"
      "joint position, velocity, acceleration and jerk limits at every instant and the tip's Cartesian\n"
      "translation and rotation velocity, acceleration and jerk limits of the limits profile.\n"
      "\n"
      "  -i, --input FILE         THROWSET .tkb (array 'throws', columns q1..qN, dq1..dqN and,\n"
      "                           when present, ddq1..ddqN, target_x, target_y, target_z) or\n"
      "                           FLIPSET (array 'flips'), columns read by name; one trajectory\n"
      "                           a row\n"
      "      --row K              only row K of the input (0-based) [every row]\n"
      "      --q LIST             one release configuration q1,...,qN [rad] (with --dq)\n"
      "      --dq LIST            its release joint velocities [rad/s]\n"
      "      --ddq LIST           its release joint accelerations, each below its limit [rad/s^2]\n"
      "                           [0,...]\n"
      "      --start LIST         start configuration, at rest [rad] [the ready pose\n"
      "                           0,-pi/4,0,-3pi/4,0,pi/2,pi/4 for 7 joints, else mid-range]\n",
      out);
  cli::RobotOptions::help(out);
  std::fputs(
      "                           [-i: the robot, profile and chain the file was made for;\n"
      "                           --q: the shipped Panda]\n",
      out);
  cli::LimitScaleOption::help(out);
  std::fprintf(out,
      "      --samples FILE       samples throw,t,q1..,dq1..,ddq1..,gripper,phase at --rate [none]\n"
      "      --csv FILE           alias of --samples FILE\n"
      "      --format F           the samples as %s (JSON Lines: the CSV's names as keys) [csv]\n"
      "      --rate HZ            sample rate, 100 to 100000; the release instant falls on a\n"
      "                           sample [1000]\n"
      "      --release-delay S    gripper open command S seconds before release, 0..10 [s] [0]\n"
      "      --no-cartesian-limit joint limits only (Cartesian peaks are still reported)\n"
      "      --select duration    per target keep the throw with the shortest approach [keep all]\n"
      "      --roll R             'drift': turn the last joint at release so that the fingers' axis\n"
      "                           is across the ball's drift from the braking hand (the ball leaves\n"
      "                           between the fingers; docs/trajectory.md); 'keep': plan to q as\n"
      "                           given; 'auto': drift for THROWSET rows, keep for --q and for\n"
      "                           FLIPSET rows (a flip is never rolled) [auto]\n",
      cli::row_formats().names().c_str());
  std::fputs("Scene (docs/robot.md; a trajectory that comes within the clearance is refused, naming\n"
             "the two bodies and the time):\n", out);
  scene_opts.help(out);
  std_opts.help(out);
  std::fputs(
      "\n"
      "Each planned throw prints 'row R: approach A s (bound B s, gap G %), braking D s, total T s,\n"
      "scale S' on stderr. A batch goes on with the next row when one row fails (its reason is\n"
      "printed).\n"
      "\n"
      "Exit status: 0 at least one trajectory planned (and written); 1 no feasible trajectory (a\n"
      "stop outside the position limits, Cartesian limits that cannot be met, every row of the\n"
      "file refused); 2 bad command line (unknown option, malformed number or list, a start or a\n"
      "--q/--dq release state outside the limits, --row past the end); 3 bad input file; 4 write\n"
      "failure.\n"
      "\n"
      "Example:\n"
      "  throw-traj --q 0,0.2,0,-1.8,0,2.0,0.8 --dq 0,1.2,0,1.0,0,0.5,0 -o traj.tkb --csv traj.csv\n",
      out);
}

int body(int argc, char** argv) {
  enum { kRow = 1000, kQ, kDq, kDdq, kStart, kCsv, kRate, kDelay, kNoCart, kSelect, kFormat, kRoll };
  cli::RobotOptions robot_opts;
  cli::LimitScaleOption scale_opt;
  cli::SceneOptions scene_opts(true);
  cli::OutputOptions std_opts("TRAJECTORY .tkb with every planned throw [none]", "no progress bar or per-throw lines on stderr");
  cli::OptionParser args("throw-traj",
                         {{"input", required_argument, 'i'}, {"row", required_argument, kRow},
                          {"q", required_argument, kQ}, {"dq", required_argument, kDq},
                          {"ddq", required_argument, kDdq},
                          {"start", required_argument, kStart}, {"csv", required_argument, kCsv},
                          {"samples", required_argument, kCsv}, {"format", required_argument, kFormat},
                          {"rate", required_argument, kRate}, {"release-delay", required_argument, kDelay},
                          {"no-cartesian-limit", no_argument, kNoCart}, {"select", required_argument, kSelect},
                          {"roll", required_argument, kRoll}},
                         {&robot_opts, &scale_opt, &scene_opts, &std_opts}, [&](std::FILE* out) { usage(out, std_opts, scene_opts); }, "i:");

  std::string input, csv, qtext, dqtext, ddqtext, starttext, delay_text;
  long row = -1;
  double rate = 1000, delay = 0;
  bool cartesian = true, select = false, have_format = false;
  std::string roll = "auto";
  throwkit::RowFormat format = throwkit::RowFormat::csv;
  int c;
  while ((c = args.next(argc, argv)) != -1) {
    const std::string& arg = args.arg();
    switch (c) {
      case 'i': input = arg; break;
      case kRow: row = cli::parse_int("--row", arg, 0, 1L << 40); break;
      case kQ: qtext = arg; break;
      case kDq: dqtext = arg; break;
      case kDdq: ddqtext = arg; break;
      case kStart: starttext = arg; break;
      case kCsv: csv = cli::output_path("--samples", arg); break;
      case kRate: rate = cli::parse_double("--rate", arg); break;
      case kDelay:
        delay = cli::parse_double("--release-delay", arg);
        delay_text = arg;
        break;
      case kNoCart: cartesian = false; break;
      case kFormat:
        format = cli::row_formats().parse("--format", arg);
        have_format = true;
        break;
      case kRoll:
        if (arg != "auto" && arg != "drift" && arg != "keep")
          throw usage_error("--roll: '" + arg + "' is not auto, drift or keep");
        roll = arg;
        break;
      case kSelect:
        // One selection only; its message names it ("is not a selection (duration)").
        if (arg != "duration") throw usage_error("--select: '" + arg + "' is not a selection (duration)");
        select = true;
        break;
    }
  }
  if (args.done()) return 0;
  cli::no_more_arguments(argc, argv);
  if (input.empty() == qtext.empty()) throw usage_error("give either -i FILE or --q LIST --dq LIST (see --help)");
  if (!qtext.empty() && dqtext.empty()) throw usage_error("--q needs --dq (see --help)");
  if (qtext.empty() && !dqtext.empty()) throw usage_error("--dq needs --q (see --help)");
  if (qtext.empty() && !ddqtext.empty()) throw usage_error("--ddq needs --q and --dq (see --help)");
  const std::string& output = std_opts.output;
  const bool quiet = std_opts.quiet;
  if (row >= 0 && input.empty()) throw usage_error("--row needs -i FILE (see --help)");
  tj::check_sample_rate(rate);
  if (!(delay >= 0 && delay <= 10)) throw usage_error("--release-delay: must be in [0, 10] s, got " + delay_text);
  if (output == "-" && csv == "-") throw usage_error("-o and --csv cannot both be '-' (stdout)");
  if (have_format && csv.empty()) throw usage_error("--format: has no effect without --samples FILE");
  if (!output.empty()) throwkit::require_writable_folder(output);
  if (!csv.empty()) throwkit::require_writable_folder(csv);

  // the robot a THROWSET or FLIPSET was made for, unless --robot/--limits name others (checked)
  // with its limits derated by --limit-scale
  const throwkit::RobotSetup setup = scale_opt.apply(
      input.empty() ? robot_opts.load() : robot_opts.load_for(throwkit::tkb::File::open(input).metadata(), input));
  const throwkit::RobotModel& robot = setup.robot;
  cli::check_outputs({{"-o", output}, {"--samples", csv}},
                     {{"-i", input}, {"--robot", robot.urdf_path()}, {"--limits", setup.limits_path}});
  cli::refuse_binary_to_terminal("-o", output, "a TRAJECTORY .tkb file");
  const int n = robot.dof();
  Eigen::VectorXd start(n);
  if (starttext.empty()) {
    start = throwkit::ready_pose(robot);
  } else {
    const std::vector<double> v = cli::parse_list("--start", starttext, n);
    start = Eigen::Map<const Eigen::VectorXd>(v.data(), n);
  }
  std::vector<tj::ReleaseRow> rows;
  if (!qtext.empty()) {
    const std::vector<double> q = cli::parse_list("--q", qtext, n), dq = cli::parse_list("--dq", dqtext, n);
    tj::ReleaseRow r;
    r.q = Eigen::Map<const Eigen::VectorXd>(q.data(), n);
    r.dq = Eigen::Map<const Eigen::VectorXd>(dq.data(), n);
    r.ddq = Eigen::VectorXd::Zero(n);
    if (!ddqtext.empty()) {
      const std::vector<double> ddq = cli::parse_list("--ddq", ddqtext, n);
      r.ddq = Eigen::Map<const Eigen::VectorXd>(ddq.data(), n);
    }
    r.target.setConstant(std::nan(""));
    rows.push_back(r);
  } else {
    rows = tj::read_release_states(input, robot, row);
  }

  tj::PlanOptions o;
  o.cartesian = cartesian;
  o.release_delay = delay;
  o.time_grid = 1 / rate;
  const throwkit::RevoluteChain chain = throwkit::RevoluteChain::from_kdl(robot.chain());
  const tj::ArmLimits arm_limits = tj::ArmLimits::from(robot, setup.profile);
  const tj::Planner planner(chain, arm_limits, o);
  // the scene: the ground below the lowest box of the rows unless given; the start must be clear
  throwkit::scene::Scene scene = scene_opts.scene();
  double lowest = 0;
  for (const tj::ReleaseRow& r : rows)
    if (std::isfinite(r.target.z())) lowest = std::min(lowest, r.target.z());
  const double ground_z = throwkit::scene::run_ground_z(scene, lowest);
  std::optional<throwkit::scene::ClearanceChecker> checker;
  if (scene_opts.enabled) {
    throwkit::scene::check_scene(scene, ground_z);
    checker.emplace(throwkit::scene::ClearanceChecker::for_arm(robot, scene_opts.link_radius,
                                                               throwkit::scene::kDefaultBallRadius,
                                                               scene_opts.collision_shapes(), start, scene.clearance,
                                                               arm_limits.ddq_max));
    throwkit::scene::require_clear_start(*checker, start, throwkit::scene::mount_and_ground(scene, ground_z));
  }
  long turned = 0, into_palm = 0, blocked_rows = 0;
  std::vector<tj::TrajectoryRecord> recs;
  long failed = 0;
  // A bar with ETA on a terminal once a batch has taken a second; silent otherwise.
  throwkit::Progress progress("throw-traj", !quiet && throwkit::stderr_is_terminal());
  progress.start("release states", rows.size());
  for (const tj::ReleaseRow& r : rows) {
    progress.add(1);
    tj::TrajectoryRecord rec;
    rec.row = r.row;
    rec.start = start;
    rec.q_r = r.q;
    rec.dq_r = r.dq;
    rec.ddq_r = r.ddq;
    rec.target = r.target;
    try {
      if (r.ball && (roll == "drift" || (roll == "auto" && !input.empty()))) {
        tj::RolledPlan p = tj::plan_rolled(planner, chain, start, r.q, r.dq, tj::kStandardGravity, r.ddq);
        rec.tr = std::move(p.tr);
        rec.q_r = p.q_r;
        if (p.roll == tj::Roll::turned) ++turned;
        if (p.drift_tip.z() < 0) {  // NaN (no drift found) compares false
          ++into_palm;
          if (!quiet)
            std::fprintf(stderr, "throw-traj: row %ld: warning: the freed ball drifts towards the palm (drift %.3g, %.3g, %.3g m in the hand's frame): the hand may carry it\n",
                         r.row, p.drift_tip.x(), p.drift_tip.y(), p.drift_tip.z());
        }
      } else {
        rec.tr = planner.plan(start, r.q, r.dq, r.ddq);
      }
    } catch (const Error& e) {
      // a single --q/--dq state ends the run with its own status; the start is the caller's for
      // every row: stop at once; a row of a file is reported and the batch goes on
      const auto* bad = dynamic_cast<const throwkit::ValueError*>(&e);
      if (input.empty() || (bad && bad->field() == "start")) throw;
      progress.finish();  // the row's line, then the bar again
      std::fprintf(stderr, "throw-traj: row %ld: %s\n", r.row, e.what());
      ++failed;
      continue;
    }
    if (checker) {
      const std::vector<throwkit::scene::Aabb> world =
          rec.target.allFinite() ? throwkit::scene::world_for(scene, rec.target, ground_z)
                                 : throwkit::scene::mount_and_ground(scene, ground_z);
      const std::string blocked = throwkit::plan::scene_violation(rec.tr, *checker, world);
      if (!blocked.empty()) {
        if (input.empty()) throw Error(Exit::no_solution, "the arm's " + blocked + " (the scene: docs/robot.md; --no-scene to plan without it)");
        progress.finish();
        std::fprintf(stderr, "throw-traj: row %ld: the arm's %s\n", r.row, blocked.c_str());
        ++failed;
        ++blocked_rows;
        continue;
      }
    }
    recs.push_back(rec);
  }
  progress.finish();
  if (select) recs = tj::select_shortest_approach(recs);
  if (!quiet)
    for (const tj::TrajectoryRecord& r : recs) {
      const tj::ThrowTrajectory& t = r.tr;
      std::fprintf(stderr,
                   "throw-traj: row %ld: approach %.4f s (joint-only bound %.4f s, gap %.2f %%), braking %.4f s, "
                   "total %.4f s, scale %.3g/%.3g, release push %.3g m/s^2\n",
                   r.row, t.approach(), t.approach_bound, 100 * (t.approach() / t.approach_bound - 1), t.braking(),
                   t.t_end, t.scale_approach, t.scale_brake, t.release_push);
    }
  if (recs.empty()) {
    std::fprintf(stderr, "throw-traj: no feasible trajectory in %zu release states; nothing written\n", rows.size());
    return static_cast<int>(Exit::no_solution);
  }
  tj::TrajectoryMeta m = tj::trajectory_meta_for(robot, setup.limits_path, "throw-traj", cli::command_line(argc, argv));
  m.rate = rate;
  m.release_delay = delay;
  m.cartesian = cartesian;
  m.limit_scale = scale_opt.scale;
  if (checker)
    m.scene = throwkit::scene::SceneRecord{
        scene, ground_z, scene_opts.collision_file,
        scene_opts.collision_file.empty() ? "" : throwkit::sha256_file_hex(scene_opts.collision_file)};
  if (!output.empty()) tj::make_trajectory_writer(recs, m).write(output);
  if (!csv.empty()) tj::write_trajectory_csv(csv, recs, rate, format);
  if (!quiet)
    std::fprintf(stderr, "throw-traj: %zu trajectories of %zu release states (%ld infeasible, %ld of them blocked by the scene, %ld with the hand rolled, %ld drifting into the palm)%s\n",
                 recs.size(), rows.size(), failed, blocked_rows, turned, into_palm, select ? ", shortest approach per target" : "");
  return 0;
}

// Library quantity -> the flag that sets it. The start and release states keep their own
// messages (they name the joint); the time grid is 1 / --rate.
const throwkit::cli::FieldFlags kFlags = {
    {"release_delay", "--release-delay"}, {"rate", "--rate"}, {"time_grid", "--rate"},
    {"mount_size", "--pedestal-size"}, {"box_size", "--box-size"}, {"box_wall", "--box-wall"},
    {"box_floor", "--box-floor"}, {"ground_z", "--ground-z"}, {"clearance", "--clearance"}, {"obstacle", "--scene"},
    {"start_clearance", "--start"}};

}  // namespace

int main(int argc, char** argv) { return throwkit::cli::run_tool("throw-traj", argc, argv, body, kFlags); }
