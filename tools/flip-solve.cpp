// flip-solve: joint velocities that flip a bottle so it lands upright (report §4.1, eq. 4.1).
#include <getopt.h>

#include <cstdio>
#include <string>
#include <vector>

#include "throwkit/io/atomic_file.hpp"
#include "throwkit/io/row_writer.hpp"
#include "cli/cli.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/progress.hpp"
#include "throwkit/flip/bottle_axis.hpp"
#include "throwkit/flip/flip_solve.hpp"
#include "throwkit/flip/flipset.hpp"
#include "throwkit/robot/robot.hpp"

namespace {

using namespace throwkit;

const cli::Choices<FlipLp> kLps({FlipLp::pinv, FlipLp::full}, flip_lp_name);
const cli::Choices<FlipPinvSolver> kSolvers({FlipPinvSolver::closed, FlipPinvSolver::simplex}, pinv_solver_name);
const cli::Choices<FlipTurn> kTurns({FlipTurn::automatic, FlipTurn::ccw, FlipTurn::cw}, flip_turn_name);
const cli::Choices<BottleAxis> kAxes({BottleAxis::x, BottleAxis::y, BottleAxis::z, BottleAxis::neg_x,
                                      BottleAxis::neg_y, BottleAxis::neg_z},
                                     bottle_axis_name);

void usage(std::FILE* out, const cli::OutputOptions& std_opts) {
  std::fprintf(out,
      "Usage: flip-solve (--q Q1,...,Qn | --grid J,J,...) [options]\n"
      "For each release configuration, the smallest-L1 joint velocity that throws a bottle held\n"
      "at its top so it turns by dtheta (|dtheta| in [pi, 2pi)) and lands on its base at\n"
      "--land-z with pitch --land-pitch (report eq. 4.1). One CSV row per feasible flip:\n"
      "q1..qn,dq1..dqn,v_r,v_z,omega,flight_time,land_x,land_z,peak_dq_ratio,cart_speed.\n"
      "\n"
      "Configurations:\n"
      "      --q LIST             one configuration, comma-separated [rad]\n"
      "      --grid J,J,...       sweep these joints (1-based) over their position limits\n"
      "      --grid-step S        grid step [rad] [0.1]\n"
      "      --base-q LIST        values of the joints not swept [rad] [0,...,0,0.785398]\n"
      "      --max-memory SIZE    refuse grids whose memory estimate exceeds SIZE (K, M, G) [4G]\n"
      "Target:\n"
      "      --land-z Z           height of the landing surface, base frame [m] [0]\n"
      "      --land-pitch A       bottle pitch at touchdown, rad or 'deg' [-90deg = upright]\n"
      "      --land-x X           also fix the landing distance of the bottle from the base\n"
      "                           z axis [m] [free]\n"
      "      --turn %s   rotation direction; auto = report's wrap [auto]\n"
      "Solver:\n"
      "      --lp %s       pinv: dq = J+ [v_r,0,v_z,0,omega,0]; full: J dq = twist,\n"
      "                           null-space motion allowed [pinv]\n"
      "      --pinv-solver %s  the pinv LP exactly in closed form, or by the\n"
      "                           dense simplex (same optimum) [closed]\n"
      "      --vz-grid N          outer v_z search: grid points before refining [16]\n"
      "      --vz-tol T           golden-section bracket at the end, at least 1e-9 [m/s] [1e-6]\n",
      kTurns.names().c_str(), kLps.names().c_str(), kSolvers.names().c_str());
  cli::ThreadsOption::help(out);
  std::fprintf(out,
      "Limits:\n"
      "      --cartesian-limit    cap |v| and |omega| at release (default on)\n"
      "      --no-cartesian-limit joint velocity box only\n"
      "      --no-rotation-limit  keep the |v| cap, drop the |omega| cap\n"
      "      --cart-speed-max V   |v| cap [m/s] [limits profile: cartesian_speed_max]\n"
      "      --cart-rot-speed-max W  |omega| cap [rad/s] [limits profile]\n"
      "Release friction:\n"
      "      --release-impulse    compensate a force on the bottle right after release\n"
      "      --release-force FX,FY  that force, throwing-plane axes [N] [1,0]\n"
      "      --release-duration T how long it acts [s] [0.02]\n"
      "      --release-node 1|2   node it acts on (1 = gripped top) [1]\n"
      "Bottle (as bottle-sim):\n"
      "      --m1 KG [0.032]  --m2 KG [0.173]  --length M [0.20]  --height M [0.22]\n"
      "      --radius M [0.033]  --gravity G [9.81]\n"
      "      --bottle-axis AX     tip-frame axis from the top to the base: %s [z]\n"
      "      --max-axis-tilt A    largest angle of that axis out of the throwing plane [rad] [0.01]\n"
      "      --point-mass         report's flight model: the gripped point flies the parabola\n"
      "                           (default: the bottle's centre of mass does, as in bottle-sim)\n"
      "Robot:\n",
      kAxes.names(",").c_str());
  cli::RobotOptions::help(out);
  std::fputs("Output:\n", out);
  std::fputs("      --flipset FILE       also write a FLIPSET .tkb file (docs/FORMAT.md)\n", out);
  std::fprintf(out, "      --format F           rows as %s (JSON Lines: the CSV's names as keys) [csv]\n",
               cli::row_formats().names().c_str());
  std_opts.help(out);
  std::fputs(
      "\n"
      "Exit status: 0 flips found; 1 none feasible (reason on stderr, nothing written); 2 bad\n"
      "command line (including q outside the joint limits or the wrong joint count); 3 bad\n"
      "input file (unreadable robot or limits profile); 4 write failure.\n"
      "\n"
      "Example:\n"
      "  flip-solve --grid 2,4,6 --grid-step 0.1 --base-q 0,0,0,0,0,0,0.785398 \\\n"
      "      --no-cartesian-limit --flipset flips.tkb -o flips.csv\n",
      out);
}

using cli::format_double;

std::string join(const std::vector<double>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + format_double(v[i]);
  return s;
}

Eigen::VectorXd to_vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// The feasible flips as CSV (header line, then one row per flip) or JSON Lines, written atomically.
void write_rows(const std::string& path, int n, const std::vector<FlipSolution>& sols, RowFormat format) {
  write_file_atomic(path, [&](const ByteSink& sink) {
    TextOut out(sink);
    RowWriter rows(out, flip_columns(n), format);
    for (const auto& s : sols)
      if (s.feasible) rows.numbers(flip_row(s));
    out.flush();
  });
}

int body(int argc, char** argv) {
  enum {
    kQ = 1000, kGrid, kGridStep, kBaseQ, kLandZ, kLandPitch, kLandX, kTurn, kLp, kPinvSolver, kVzGrid,
    kVzTol, kCart, kNoCart, kNoRot, kCartV, kCartW, kImpulse, kForce, kDuration, kNode, kM1, kM2,
    kLength, kHeight, kRadius, kGravity, kAxis, kTilt, kFlipset, kPointMass, kMaxMem, kFormat
  };
  cli::RobotOptions robot_opts;
  cli::ThreadsOption threads;
  cli::OutputOptions std_opts("rows file [stdout]; not written when no flip is feasible",
                              "no progress bar or summary line on stderr", "-");
  cli::OptionParser args(
      "flip-solve",
      {{"q", required_argument, kQ}, {"grid", required_argument, kGrid},
       {"grid-step", required_argument, kGridStep}, {"base-q", required_argument, kBaseQ},
       {"land-z", required_argument, kLandZ}, {"land-pitch", required_argument, kLandPitch},
       {"land-x", required_argument, kLandX}, {"turn", required_argument, kTurn},
       {"lp", required_argument, kLp}, {"pinv-solver", required_argument, kPinvSolver},
       {"vz-grid", required_argument, kVzGrid}, {"vz-tol", required_argument, kVzTol},
       {"cartesian-limit", no_argument, kCart},
       {"no-cartesian-limit", no_argument, kNoCart}, {"no-rotation-limit", no_argument, kNoRot},
       {"cart-speed-max", required_argument, kCartV},
       {"cart-rot-speed-max", required_argument, kCartW},
       {"release-impulse", no_argument, kImpulse}, {"release-force", required_argument, kForce},
       {"release-duration", required_argument, kDuration},
       {"release-node", required_argument, kNode}, {"m1", required_argument, kM1},
       {"m2", required_argument, kM2}, {"length", required_argument, kLength},
       {"height", required_argument, kHeight}, {"radius", required_argument, kRadius},
       {"gravity", required_argument, kGravity}, {"bottle-axis", required_argument, kAxis},
       {"max-axis-tilt", required_argument, kTilt}, {"flipset", required_argument, kFlipset},
       {"point-mass", no_argument, kPointMass}, {"max-memory", required_argument, kMaxMem},
       {"format", required_argument, kFormat}},
      {&robot_opts, &threads, &std_opts}, [&](std::FILE* out) { usage(out, std_opts); });

  FlipOptions o;
  std::vector<double> q_one, base_q;
  bool have_q = false, have_base_q = false, have_grid_step = false;
  std::vector<int> grid;
  double grid_step = 0.1;
  uint64_t max_memory = 4ULL << 30;
  std::string flipset;
  bool impulse = false;
  std::optional<double> cart_v, cart_w;
  BottleForce force = default_release_force();
  BottleAxis axis = BottleAxis::z;
  RowFormat format = RowFormat::csv;

  int c;
  while ((c = args.next(argc, argv)) != -1) {
    const std::string& arg = args.arg();
    switch (c) {
      case kQ: q_one = cli::parse_list("--q", arg); have_q = true; break;
      case kGrid: grid = cli::parse_joint_list("--grid", arg, 32); break;
      case kGridStep: grid_step = cli::parse_double("--grid-step", arg); have_grid_step = true; break;
      case kBaseQ: base_q = cli::parse_list("--base-q", arg); have_base_q = true; break;
      case kLandZ: o.land_z = cli::parse_double("--land-z", arg); break;
      case kLandPitch: o.land_pitch = cli::parse_angle("--land-pitch", arg); break;
      case kLandX: o.land_x = cli::parse_double("--land-x", arg); break;
      case kTurn: o.turn = kTurns.parse("--turn", arg); break;
      case kLp: o.lp = kLps.parse("--lp", arg); break;
      case kPinvSolver: o.pinv_solver = kSolvers.parse("--pinv-solver", arg); break;
      case kVzGrid: o.vz_grid = static_cast<int>(cli::parse_int("--vz-grid", arg, 2, 100000)); break;
      case kVzTol: o.vz_tol = cli::parse_double("--vz-tol", arg); break;
      case kCart: o.cart_speed_limit = o.cart_rot_limit = true; break;
      case kNoCart: o.cart_speed_limit = o.cart_rot_limit = false; break;
      case kNoRot: o.cart_rot_limit = false; break;
      case kCartV: cart_v = cli::parse_double("--cart-speed-max", arg); break;
      case kCartW: cart_w = cli::parse_double("--cart-rot-speed-max", arg); break;
      case kImpulse: impulse = true; break;
      case kForce: {
        const auto f = cli::parse_list("--release-force", arg, 2);
        force.fx = f[0];
        force.fy = f[1];
        break;
      }
      case kDuration: force.duration = cli::parse_double("--release-duration", arg); break;
      case kNode: force.node = static_cast<int>(cli::parse_int("--release-node", arg, 1, 2)); break;
      case kM1: o.bottle.m1 = cli::parse_double("--m1", arg); break;
      case kM2: o.bottle.m2 = cli::parse_double("--m2", arg); break;
      case kLength: o.bottle.length = cli::parse_double("--length", arg); break;
      case kHeight: o.bottle.height = cli::parse_double("--height", arg); break;
      case kRadius: o.bottle.radius = cli::parse_double("--radius", arg); break;
      case kGravity: o.bottle.gravity = cli::parse_double("--gravity", arg); break;
      case kAxis: axis = kAxes.parse("--bottle-axis", arg); break;
      case kTilt: o.max_axis_tilt = cli::parse_angle("--max-axis-tilt", arg); break;
      case kFlipset: flipset = cli::output_path("--flipset", arg); break;
      case kPointMass: o.point_mass = true; break;
      case kMaxMem: max_memory = cli::parse_size("--max-memory", arg); break;
      case kFormat: format = cli::row_formats().parse("--format", arg); break;
    }
  }
  if (args.done()) return 0;
  cli::no_more_arguments(argc, argv);
  const std::string& output = std_opts.output;
  if (have_q == !grid.empty()) throw usage_error("give exactly one of --q and --grid (see --help)");
  // Options that would do nothing are refused, not silently ignored.
  if (have_q && have_grid_step) throw usage_error("--grid-step: has no effect with --q (it is the --grid step)");
  if (have_q && have_base_q) throw usage_error("--base-q: has no effect with --q (it fills the joints --grid does not sweep)");
  cli::require_distinct_outputs({{"--flipset", flipset}, {"-o", output}});
  cli::refuse_binary_to_terminal("--flipset", flipset, "a FLIPSET .tkb file");
  o.bottle_axis = bottle_axis_vector(axis);
  if (impulse) o.release_force = force;

  for (const std::string* path : {&output, static_cast<const std::string*>(&flipset)})  // refuse before solving, not after
    if (!path->empty()) require_writable_folder(*path);
  const RobotSetup loaded = robot_opts.load();
  const RobotModel& robot = loaded.robot;
  cli::check_outputs({{"--flipset", flipset}, {"-o", output}},
                     {{"--robot", robot.urdf_path()}, {"--limits", loaded.limits_path}});
  const LimitsProfile& prof = loaded.profile;
  const int n = robot.dof();
  o.cart_speed_max = cart_v ? *cart_v : prof.cart_speed_max;
  o.cart_rot_speed_max = cart_w ? *cart_w : prof.cart_rot_speed_max;
  o.validate();

  std::vector<Eigen::VectorXd> qs;
  if (have_q) {
    if (static_cast<int>(q_one.size()) != n)
      throw usage_error("--q: has " + std::to_string(q_one.size()) + " values, robot has " + std::to_string(n) +
                        " joints");
    qs.push_back(to_vec(q_one));
  } else {
    const Eigen::VectorXd base = have_base_q ? to_vec(base_q) : flip_default_base_q(n);
    if (!have_base_q) base_q.assign(base.data(), base.data() + base.size());
    qs = flip_grid(robot, base, grid, grid_step, max_memory);
  }
  // A bar with ETA on a terminal once the grid has run for a second; silent otherwise.
  Progress progress("flip-solve", !std_opts.quiet && stderr_is_terminal());
  progress.start("configurations", qs.size());
  const std::vector<FlipSolution> sols = flip_solve_all(robot, o, qs, threads.threads, &progress);
  progress.finish();

  long feasible = 0;
  const std::vector<std::string> columns = flip_columns(n);
  for (const auto& s : sols) {
    feasible += s.feasible;
    if (s.feasible) cli::require_finite("result", columns, flip_row(s));  // never report inf/nan as a flip
  }
  const std::string mode = std::string(flip_lp_name(o.lp)) + " LP, Cartesian limit " +
                           (o.cart_speed_limit ? (o.cart_rot_limit ? "|v| and |omega|" : "|v| only") : "off");
  if (feasible == 0) {
    if (qs.size() == 1)
      std::fprintf(stderr, "flip-solve: no feasible flip (%s): %s\n", mode.c_str(), sols[0].reason.c_str());
    else
      std::fprintf(stderr, "flip-solve: no feasible flip in %zu configurations (%s); first: %s\n", qs.size(),
                   mode.c_str(), sols[0].reason.c_str());
    return static_cast<int>(Exit::no_solution);
  }

  // The FLIPSET and the CSV are one result: run_tool commits both or neither (io/output_set.hpp).
  if (!flipset.empty()) {
    FlipsetRun run;
    run.command = cli::command_line(argc, argv);
    run.limits_path = loaded.limits_path;
    if (have_q) {
      run.q = to_vec(q_one);
    } else {
      run.grid_joints = grid;
      run.grid_step = grid_step;
      run.base_q = to_vec(base_q);
    }
    write_flipset(flipset, robot, o, run, sols);
  }
  write_rows(output, n, sols, format);
  if (!std_opts.quiet)
    std::fprintf(stderr, "flip-solve: %ld of %zu configurations feasible (%s)\n", feasible, qs.size(),
                 mode.c_str());
  if (!std_opts.quiet && have_q) {
    const BottleState b = release_state(sols[0]);
    std::fprintf(stderr, "flip-solve: replay: bottle-sim --state %s --floor %s\n",
                 join({b.x, b.y, b.vx, b.vy, b.theta, b.omega}).c_str(),
                 format_double(o.land_z).c_str());
  }
  return 0;
}

// Library quantity -> the flag that sets it.
const cli::FieldFlags kFlags = {
    {"q", "--q"},
    {"grid", "--grid"},
    {"grid_step", "--grid-step"},
    {"max_memory", "--max-memory"},
    {"base_q", "--base-q"},
    {"land_z", "--land-z"},
    {"land_pitch", "--land-pitch"},
    {"land_x", "--land-x"},
    {"vz_grid", "--vz-grid"},
    {"vz_tol", "--vz-tol"},
    {"cart_speed_max", "--cart-speed-max"},
    {"cart_rot_speed_max", "--cart-rot-speed-max"},
    {"max_axis_tilt", "--max-axis-tilt"},
    {"bottle_axis", "--bottle-axis"},
    {"force", "--release-force"},
    {"force_duration", "--release-duration"},
    {"force_node", "--release-node"},
    {"m1", "--m1"},
    {"m2", "--m2"},
    {"length", "--length"},
    {"height", "--height"},
    {"radius", "--radius"},
    {"gravity", "--gravity"}};

}  // namespace

int main(int argc, char** argv) { return throwkit::cli::run_tool("flip-solve", argc, argv, body, kFlags); }
