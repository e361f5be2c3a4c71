// throw-sim: every planned throw of a TRAJECTORY file executed in MuJoCo (arm, gripper, ball,
// box, ground; or a bottle flip onto the ground); where the object is released, lands and comes
// to rest, and whether it ends in the box / standing (docs/sim.md).
#include <getopt.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/progress.hpp"
#include "throwkit/io/atomic_file.hpp"
#include "throwkit/io/row_writer.hpp"
#include "throwkit/io/sha256.hpp"
#include "throwkit/robot/robot.hpp"
#include "throwkit/robot/robot_provenance.hpp"
#include "throwkit/flip/flipset.hpp"
#include "throwkit/sim/flip_targets.hpp"
#include "throwkit/sim/mjcf_scene.hpp"
#include "throwkit/sim/sim_batch.hpp"
#include "throwkit/sim/sim_model.hpp"
#include "throwkit/sim/sim_rows.hpp"
#include "throwkit/sim/simresult_file.hpp"
#include "throwkit/sim/trajectory_check.hpp"
#include "throwkit/trajectory/trajectory_file.hpp"

namespace {

using throwkit::usage_error;
namespace cli = throwkit::cli;
namespace sim = throwkit::sim;
namespace tj = throwkit::trajectory;

const cli::Choices<throwkit::RowFormat> kFormats({throwkit::RowFormat::csv, throwkit::RowFormat::jsonl},
                                                 throwkit::row_format_name);

void usage(std::FILE* out, const cli::OutputOptions& std_opts) {
  std::fputs(
      "Usage: throw-sim -i TRAJECTORY.tkb [--throw K] [options]\n"
      "Executes every planned throw of a TRAJECTORY file (throw-traj) in the MuJoCo physics engine:\n"
      "the arm plays the trajectory back, the ball starts held between the fingers, the fingers open\n"
      "at the gripper command, and the ball flies into an open box centred on the throw's target.\n"
      "One row per throw and trial: measured release vs planned, crossing of the target height,\n"
      "resting place, in_box. With --flipset the trajectories are flip-solve's bottle flips: the\n"
      "bottle is flipped onto the ground at the FLIPSET's land_z, and each row says whether it\n"
      "ends upright.\n"
      "\n"
      "  -i, --input FILE         TRAJECTORY .tkb (targets from its THROWSET rows)\n"
      "      --flipset FILE       the FLIPSET the trajectories were planned from (throw-traj -i\n"
      "                           FILE): simulate its bottle, landing on the ground at its land_z\n"
      "      --upright-tol A      a bottle resting within A of the vertical is upright (rad, or\n"
      "                           with 'deg') [10deg]\n"
      "      --throw K            only the K-th throw of the file (0-based) [every throw]\n"
      "      --throws A:B         only throws A to B-1 of the file (a shard; rows as in the whole\n"
      "                           run, scripts/sim-shard.sh) [every throw]\n"
      "      --target X,Y,Z       box target for every throw [m] [the file's target]\n"
      "      --box-size X,Y,H     inner box size; the floor is H below the target [0.25,0.25,0.15]\n"
      "      --box-wall T         wall thickness, outside the inner size [m] [0.02]\n"
      "      --box-floor T        floor thickness, below the inner floor [m] [0.1: a thinner floor\n"
      "                           lets fast balls through MuJoCo's soft contacts]\n"
      "      --ground-z Z         ground height [m] [0.1 m below the lowest box floor, at most 0]\n"
      "      --radius R           ball radius, at least 0.001 and below the open hand's 0.04 [m]\n"
      "                           [0.03]\n"
      "      --mass M             ball mass, 0.001 to 10 [kg] [0.06]\n"
      "      --friction A,B,C     sliding, torsional, rolling friction [MuJoCo: 1,0.005,0.0001]\n"
      "      --solref T,D         contact time constant [s], damping ratio [MuJoCo: 0.02,1]\n"
      "      --solimp D0,DW,W     contact impedance [MuJoCo: 0.9,0.95,0.001]\n"
      "      --condim N           contact dimensionality 1, 3, 4 or 6 [MuJoCo: 3]\n"
      "      --timestep S         simulation step, 1e-5 to 0.01 [s] [0.001]\n"
      "      --finger-speed V     opening speed of each finger [m/s] [0.05, Franka Hand]\n"
      "      --gripper-delay S    from the open command to the fingers moving [s] [0]\n"
      "      --release-delay S    issue the open command S before the trajectory's gripper time, to\n"
      "                           compensate a gripper delay, -1..1 [s] [0]\n"
      "      --speed-scale F      play the trajectory back at F times its speed, so the release\n"
      "                           velocity is F times the planned one, 0.05 <= F <= 1.5 [1]\n"
      "      --trials N           trials per throw [1]\n"
      "      --release-jitter S   standard deviation of the open command time per trial [s] [0]\n"
      "      --speed-noise F      standard deviation of the relative release speed (playback rate)\n"
      "                           per trial [0]\n"
      "      --seed N             random seed of the trials [1]\n"
      "      --trace FILE         CSV of the ball's path at every step (throw, trial, t, x..vz, held,\n"
      "                           planned point-mass flight plan_x..plan_z) [none]\n"
      "      --format F           csv or jsonl [csv]\n"
      "      --max-memory SIZE    refuse a batch whose rows (and --trace) would need more than SIZE\n"
      "                           (K, M, G) [4G]\n",
      out);
  cli::RobotOptions::help(out);
  cli::ThreadsOption::help(out);
  std_opts.help(out);
  std::fputs(
      "\n"
      "A summary (share in the box, landing error) goes to stderr; with --trials > 1 also each\n"
      "throw's success rate.\n"
      "\n"
      "Exit status: 0 every throw simulated, at least one trial in the box; 1 simulated, but no trial\n"
      "ended in the box (the rows are written); 2 bad command line (unknown option, malformed number,\n"
      "a --target box that intersects the robot base or reaches below the ground, --throw past the\n"
      "end; in a batch a throw whose own box is refused is skipped with its reason on stderr, and\n"
      "when every box is refused it is exit 1 with no rows); 3 bad\n"
      "input file (not a TRAJECTORY, planned for another robot, a trajectory outside the joint\n"
      "limits, a throw without a target and no --target); 4 write or internal failure.\n"
      "\n"
      "Example:\n"
      "  throw-sim -i traj.tkb --trials 20 --release-jitter 0.01 -o sim.csv\n",
      out);
}

Eigen::Vector3d vec3(const std::string& flag, const std::string& text) {
  const std::vector<double> v = cli::parse_list(flag, text, 3);
  return {v[0], v[1], v[2]};
}

int body(int argc, char** argv) {
  enum {
    kThrow = 1000, kThrows, kFlipset, kUpright, kTarget, kBox, kBoxWall, kBoxFloor, kGround, kRadius, kMass, kFriction, kSolref, kSolimp, kCondim, kStep,
    kFingerSpeed, kGripperDelay, kReleaseDelay, kSpeedScale, kTrials, kJitter, kNoise, kSeed, kTrace, kFormat, kMaxMem
  };
  cli::RobotOptions robot_opts;
  cli::ThreadsOption threads_opt;
  cli::OutputOptions std_opts("result rows (CSV or JSON Lines; a name ending in .tkb: a SIMRESULT file)\n"
                              "                           [stdout]",
                              "no summary on stderr", "-");
  cli::OptionParser args(
      "throw-sim",
      {{"input", required_argument, 'i'},          {"throw", required_argument, kThrow},
       {"throws", required_argument, kThrows},
       {"flipset", required_argument, kFlipset},   {"upright-tol", required_argument, kUpright},
       {"target", required_argument, kTarget},     {"box-size", required_argument, kBox},
       {"box-wall", required_argument, kBoxWall},   {"box-floor", required_argument, kBoxFloor},
       {"ground-z", required_argument, kGround},   {"radius", required_argument, kRadius},
       {"mass", required_argument, kMass},         {"friction", required_argument, kFriction},
       {"solref", required_argument, kSolref},     {"solimp", required_argument, kSolimp},
       {"condim", required_argument, kCondim},     {"timestep", required_argument, kStep},
       {"finger-speed", required_argument, kFingerSpeed}, {"gripper-delay", required_argument, kGripperDelay},
       {"release-delay", required_argument, kReleaseDelay}, {"speed-scale", required_argument, kSpeedScale},
       {"trials", required_argument, kTrials},     {"release-jitter", required_argument, kJitter},
       {"speed-noise", required_argument, kNoise}, {"seed", required_argument, kSeed},
       {"trace", required_argument, kTrace},       {"format", required_argument, kFormat},
       {"max-memory", required_argument, kMaxMem}},
      {&robot_opts, &threads_opt, &std_opts}, [&](std::FILE* out) { usage(out, std_opts); }, "i:");

  std::string input, trace, flipset;
  std::vector<std::string> ball_flags;  // given options that only a ball's scene has
  bool have_upright = false;
  long only = -1, range_a = -1, range_b = -1;
  bool have_target = false, have_ground = false, have_box = false, have_wall = false, have_floor = false;
  uint64_t max_memory = 4ULL << 30;
  Eigen::Vector3d target_override = Eigen::Vector3d::Zero();
  sim::SceneSpec spec;
  sim::BatchOptions bo;
  throwkit::RowFormat format = throwkit::RowFormat::csv;
  int c;
  // options of a ball's scene only (a flip has no box and brings its bottle)
  const std::pair<int, const char*> ball_only[] = {{kTarget, "--target"},   {kBox, "--box-size"},
                                                   {kBoxWall, "--box-wall"}, {kBoxFloor, "--box-floor"},
                                                   {kGround, "--ground-z"},  {kRadius, "--radius"},
                                                   {kMass, "--mass"}};
  while ((c = args.next(argc, argv)) != -1) {
    const std::string& arg = args.arg();
    for (const auto& [code, flag] : ball_only)
      if (c == code) ball_flags.emplace_back(flag);
    switch (c) {
      case 'i': input = arg; break;
      case kFlipset: flipset = arg; break;
      case kUpright:
        spec.object.upright_tol = cli::parse_angle("--upright-tol", arg);
        have_upright = true;
        break;
      case kThrow: only = cli::parse_int("--throw", arg, 0, 1L << 40); break;
      case kThrows: {
        const auto colon = arg.find(':');
        if (colon == std::string::npos) throw usage_error("--throws: '" + arg + "' is not A:B");
        range_a = cli::parse_int("--throws", arg.substr(0, colon), 0, 1L << 40);
        range_b = cli::parse_int("--throws", arg.substr(colon + 1), 0, 1L << 40);
        if (range_b < range_a) throw usage_error("--throws: B is below A in '" + arg + "'");
        break;
      }
      case kTarget:
        target_override = vec3("--target", arg);
        have_target = true;
        break;
      case kBox:
        spec.box.size = vec3("--box-size", arg);
        have_box = true;
        break;
      case kBoxWall:
        spec.box.wall = cli::parse_double("--box-wall", arg);
        have_wall = true;
        break;
      case kBoxFloor:
        spec.box.floor = cli::parse_double("--box-floor", arg);
        have_floor = true;
        break;
      case kGround:
        spec.ground_z = cli::parse_double("--ground-z", arg);
        have_ground = true;
        break;
      case kRadius: spec.object.radius = cli::parse_double("--radius", arg); break;
      case kMass: spec.object.mass = cli::parse_double("--mass", arg); break;
      case kFriction: spec.contact.friction = vec3("--friction", arg); break;
      case kSolref: {
        const std::vector<double> v = cli::parse_list("--solref", arg, 2);
        spec.contact.solref = {v[0], v[1]};
        break;
      }
      case kSolimp: spec.contact.solimp = vec3("--solimp", arg); break;
      case kCondim: spec.contact.condim = static_cast<int>(cli::parse_int("--condim", arg, 1, 6)); break;
      case kStep: spec.timestep = cli::parse_double("--timestep", arg); break;
      case kFingerSpeed: spec.gripper.finger_speed = cli::parse_double("--finger-speed", arg); break;
      case kGripperDelay: bo.gripper_delay = cli::parse_double("--gripper-delay", arg); break;
      case kReleaseDelay: bo.release_delay = cli::parse_double("--release-delay", arg); break;
      case kSpeedScale: bo.speed_scale = cli::parse_double("--speed-scale", arg); break;
      case kTrials: bo.trials = static_cast<int>(cli::parse_int("--trials", arg, 1, 1000000)); break;
      case kJitter: bo.release_jitter = cli::parse_double("--release-jitter", arg); break;
      case kNoise: bo.speed_noise = cli::parse_double("--speed-noise", arg); break;
      case kSeed: bo.seed = static_cast<uint64_t>(cli::parse_int("--seed", arg, 0, 1L << 62)); break;
      case kTrace: trace = cli::output_path("--trace", arg); break;
      case kFormat: format = kFormats.parse("--format", arg); break;
      case kMaxMem: max_memory = cli::parse_size("--max-memory", arg); break;
    }
  }
  if (args.done()) return 0;
  cli::no_more_arguments(argc, argv);
  if (input.empty()) throw usage_error("give the trajectory file with -i FILE (see --help)");
  if (!flipset.empty() && !ball_flags.empty())
    throw usage_error(ball_flags.front() + ": a bottle flip (--flipset) has no box; it lands on the ground at the "
                      "FLIPSET's land_z, and the bottle's size and mass are the FLIPSET's");
  if (flipset.empty() && have_upright) throw usage_error("--upright-tol: only a bottle flip (--flipset) stands upright");
  const std::string& output = std_opts.output;
  throwkit::require_writable_folder(output);
  if (!trace.empty()) throwkit::require_writable_folder(trace);
  const bool tkb_out = output.size() > 4 && output.compare(output.size() - 4, 4, ".tkb") == 0;
  bo.threads = threads_opt.threads;
  bo.trace = !trace.empty();
  sim::check_batch_options(bo);

  tj::TrajectoryFile file = tj::read_trajectory_file(input);
  // the robot the trajectories were planned for, unless --robot/--limits say otherwise
  const throwkit::RobotSetup setup = robot_opts.load_for(
      {{"robot", file.meta.robot}, {"robot_sha256", file.meta.robot_sha256}, {"limits", file.meta.limits},
       {"limits_sha256", file.meta.limits_sha256}, {"base", file.meta.base}, {"tip", file.meta.tip}},
      input);
  const throwkit::RobotModel& robot = setup.robot;
  cli::check_outputs({{"-o", output}, {"--trace", trace}}, {{"-i", input},
                                                            {"--flipset", flipset},
                                                            {"--robot", robot.urdf_path()},
                                                            {"--limits", setup.limits_path}});
  // The default ground is below the lowest box of the whole file, so that a throw simulated alone
  // (--throw, --throws) meets the same ground as in the whole run and gets the same row.
  double lowest = have_target ? target_override.z() : 0;
  for (std::size_t k = 0; k < file.records.size() && !have_target; ++k)
    if (std::isfinite(file.records[k].target.z()))
      lowest = k == 0 ? file.records[k].target.z() : std::min(lowest, file.records[k].target.z());
  if (only >= 0 && range_a >= 0) throw usage_error("--throws: give --throw K or --throws A:B, not both");
  if (range_a >= 0) {
    const long count = static_cast<long>(file.records.size());
    if (range_b > count)
      throw usage_error("--throws: " + std::to_string(range_a) + ":" + std::to_string(range_b) +
                        " goes past the last throw (" + std::to_string(count) + " throws)");
    if (range_a == range_b) throw usage_error("--throws: " + std::to_string(range_a) + ":" + std::to_string(range_b) + " is empty");
    file.records.erase(file.records.begin() + range_b, file.records.end());
    file.records.erase(file.records.begin(), file.records.begin() + range_a);
    bo.first_index = static_cast<std::size_t>(range_a);
  }
  if (only >= 0) {
    if (only >= static_cast<long>(file.records.size()))
      throw usage_error("--throw: throw " + std::to_string(only) + " is past the last throw (" +
                        std::to_string(file.records.size()) + " throws)");
    file.records = {file.records[static_cast<std::size_t>(only)]};
    bo.first_index = static_cast<std::size_t>(only);
  }
  const auto record_of = [&](const sim::TrialResult& r) -> const tj::TrajectoryRecord& {
    return file.records[r.index - bo.first_index];
  };
  sim::check_trajectory_for_robot(file, robot, input, 1e-3);

  const bool flips = !flipset.empty();
  std::vector<Eigen::Vector3d> targets;
  if (flips) {
    const throwkit::FlipsetFile f = throwkit::read_flipset(flipset, robot);
    spec.object = sim::bottle_object(f, spec.object.upright_tol);
    spec.gravity = f.bottle.gravity;
    if (!(f.land_z <= 0))
      throw throwkit::file_error(flipset, "lands at land_z = " + throwkit::format_double(f.land_z) +
                                              " m, above the robot base; throw-sim's landing surface is the ground "
                                              "plane, which must not be above the base (z = 0)");
    spec.ground_z = f.land_z;
    targets = sim::flip_targets(file, f, robot, flipset);
  }
  for (std::size_t k = 0; k < file.records.size() && !flips; ++k) {
    const Eigen::Vector3d t = have_target ? target_override : file.records[k].target;
    if (!t.allFinite())
      throw throwkit::file_error(input, "throw " + std::to_string(k) +
                                            " has no target (planned from --q/--dq); give --target X,Y,Z");
    targets.push_back(t);
  }
  // the scene the throws were planned around (throw-plan records it); given options override it
  std::string scene_note;
  if (file.meta.scene && !flips) {
    const throwkit::scene::SceneRecord& rec = *file.meta.scene;
    spec.mount = rec.scene.mount;
    spec.obstacles = rec.scene.obstacles;
    if (!rec.collision.empty()) {  // the arm's shapes it was planned with
      const std::string sha = throwkit::sha256_file_hex(rec.collision);
      if (sha != rec.collision_sha256)
        throw throwkit::file_error(rec.collision, "SHA-256 " + sha.substr(0, 16) + "... differs from the " +
                                                      rec.collision_sha256.substr(0, 16) + "... " + input + " was planned with");
      spec.arm_shapes = throwkit::scene::read_collision_file(rec.collision);
    }
    std::string overridden;
    if (!have_box) spec.box.size = rec.scene.box.size; else overridden += " --box-size";
    if (!have_wall) spec.box.wall = rec.scene.box.wall; else overridden += " --box-wall";
    if (!have_floor) spec.box.floor = rec.scene.box.floor; else overridden += " --box-floor";
    if (!have_ground) spec.ground_z = rec.ground_z; else overridden += " --ground-z";
    have_ground = true;
    scene_note = std::string("the scene recorded in ") + input + " (" + throwkit::scene::mount_kind_name(rec.scene.mount.kind) +
                 " " + throwkit::format_double(rec.scene.mount.size.x()) + " x " +
                 throwkit::format_double(rec.scene.mount.size.y()) + " m, ground z = " +
                 throwkit::format_double(spec.ground_z) + " m, " + std::to_string(spec.obstacles.size()) + " obstacles)" +
                 (overridden.empty() ? "" : ", overridden by" + overridden);
  }
  if (!have_ground && !flips) spec.ground_z = sim::default_ground_z(lowest, spec.box);
  sim::check_scene(spec);
  // A box the user placed (--target) that cannot stand is their mistake (exit 2). In a batch, a
  // throw whose own box cannot stand is skipped with its reason, and the batch goes on.
  long skipped = 0;
  std::string first_reason;
  std::vector<std::string> skip_lines;  // printed once the batch is known to go on (else one error line)
  for (std::size_t k = 0; k < targets.size() && !flips; ++k) {
    if (have_target) {
      sim::check_box_placement(targets[k], spec);
      continue;
    }
    try {
      sim::check_box_placement(targets[k], spec);
    } catch (const throwkit::Error& e) {
      if (first_reason.empty()) first_reason = e.what();
      skip_lines.push_back("throw-sim: throw " + std::to_string(k + bo.first_index) + " (row " +
                           std::to_string(file.records[k].row) + "): skipped: " + e.what());
      targets[k].setConstant(std::nan(""));
      ++skipped;
    }
  }
  // Every box refused: nothing to simulate, the rows (none) are still written and it is exit 1,
  // like a batch with no trial in the box (a shard of refused throws is a normal shard).
  const bool none_left = skipped == static_cast<long>(targets.size());
  if (!std_opts.quiet)
    for (const std::string& line : skip_lines) std::fprintf(stderr, "%s\n", line.c_str());
  const Eigen::Vector3d first_target = [&] {
    for (const Eigen::Vector3d& t : targets)
      if (t.allFinite()) return t;
    return Eigen::Vector3d(1, 0, 0);
  }();

  const double need = sim::batch_memory(file.records, bo, spec.timestep);
  if (!(need <= static_cast<double>(max_memory)))
    throw usage_error("--max-memory: " + std::to_string(file.records.size()) + " throws x " + std::to_string(bo.trials) +
                      " trials" + (bo.trace ? " with a trace" : "") + " need about " + cli::human_bytes(need) +
                      " of memory, above the memory limit " + cli::human_bytes(static_cast<double>(max_memory)));
  const sim::SimModel model(robot, spec, first_target);
  throwkit::Progress progress("throw-sim", !std_opts.quiet && throwkit::stderr_is_terminal());
  progress.start("simulating", (file.records.size() - static_cast<std::size_t>(skipped)) * static_cast<uint64_t>(bo.trials));
  const std::vector<sim::TrialResult> results =
      sim::run_batch(model, robot, file.records, targets, bo, [&](uint64_t n) { progress.add(n); });
  progress.finish();

  if (tkb_out) {
    sim::SimresultMeta meta;
    meta.provenance = throwkit::robot_provenance(robot, setup.limits_path);
    meta.provenance.tool = "throw-sim";
    meta.provenance.command = cli::command_line(argc, argv);
    meta.trajectory = input;
    meta.trajectory_sha256 = throwkit::sha256_file_hex(input);
    if (flips) {
      meta.flipset = flipset;
      meta.flipset_sha256 = throwkit::sha256_file_hex(flipset);
    }
    meta.scene = spec;
    meta.geoms = model.geom_names();
    meta.batch = bo;
    std::vector<long> rows;
    for (const sim::TrialResult& r : results) rows.push_back(record_of(r).row);
    sim::make_simresult_writer(results, rows, meta).write(output);
  } else {
    throwkit::write_file_atomic(output, [&](const throwkit::ByteSink& sink) {
      throwkit::TextOut out(sink);
      throwkit::RowWriter rows(out, sim::result_columns(), format);
      for (const sim::TrialResult& r : results) rows.row(sim::result_cells(r, record_of(r).row));
      out.flush();
    });
  }
  if (!trace.empty())
    throwkit::write_file_atomic(trace, [&](const throwkit::ByteSink& sink) {
      throwkit::TextOut out(sink);
      throwkit::RowWriter rows(out, sim::trace_columns());
      for (const sim::TrialResult& r : results) sim::trace_rows(r, rows);
      out.flush();
    });

  const sim::BatchSummary s = sim::summarize(results, file.records.size(), bo.first_index);
  const char* success = flips ? "upright" : "in the box";
  const long successes = flips ? s.upright : s.in_box;
  if (!std_opts.quiet) {
    if (bo.trials > 1)
      for (std::size_t k = 0; k < s.rate.size(); ++k)
        if (!std::isnan(s.rate[k]))
          std::fprintf(stderr, "throw-sim: throw %zu (row %ld): %.1f %% of %d trials %s\n", k + bo.first_index,
                       file.records[k].row, 100 * s.rate[k], bo.trials, success);
    std::fprintf(stderr,
                 "throw-sim: %ld of %ld trials %s (%.1f %%); landing error %s: median "
                 "%.4f m, 95 %% %.4f m, max %.4f m (%ld %s)%s\n",
                 successes, s.trials, success,
                 s.trials ? 100.0 * static_cast<double>(successes) / static_cast<double>(s.trials) : 0.0,
                 flips ? "of the base centre at touchdown" : "at the target height", s.median_error, s.p95_error,
                 s.max_error, s.crossed, flips ? "touched down" : "crossed it",
                 skipped ? (", " + std::to_string(skipped) + " throws skipped (box refused)").c_str() : "");
    if (!scene_note.empty()) std::fprintf(stderr, "throw-sim: scene: %s\n", scene_note.c_str());
    if (s.hit_arm)
      std::fprintf(stderr, "throw-sim: in %ld trials the %s touched the arm again after the release (column hit_arm)\n",
                   s.hit_arm, flips ? "bottle" : "ball");
    if (s.arm_contact)
      std::fprintf(stderr, "throw-sim: in %ld trials the arm touched the scenery or itself (column arm_contact)\n",
                   s.arm_contact);
    if (s.breached)
      std::fprintf(stderr,
                   "throw-sim: warning: in %ld trials the ball sank through the box floor or a wall (MuJoCo's soft "
                   "contact; column breach): raise --box-floor / --box-wall\n",
                   s.breached);
  }
  if (successes > 0) return 0;
  if (none_left)
    std::fprintf(stderr, "throw-sim: nothing simulated: every throw's box was refused (%ld), the first: %s\n", skipped,
                 first_reason.c_str());
  else if (std_opts.quiet)
    std::fprintf(stderr, "throw-sim: none of %ld trials ended %s\n", s.trials, success);
  return static_cast<int>(throwkit::Exit::no_solution);
}

// Library quantity -> the flag that sets it.
const throwkit::cli::FieldFlags kFlags = {
    {"object_radius", "--radius"},    {"object_mass", "--mass"},          {"box_size", "--box-size"}, {"box_wall", "--box-wall"}, {"box_floor", "--box-floor"},
    {"timestep", "--timestep"},       {"friction", "--friction"},         {"solref", "--solref"},
    {"solimp", "--solimp"},           {"condim", "--condim"},             {"finger_speed", "--finger-speed"},
    {"ground_z", "--ground-z"},       {"trials", "--trials"},             {"release_jitter", "--release-jitter"},
    {"speed_noise", "--speed-noise"}, {"release_delay", "--release-delay"}, {"gripper_delay", "--gripper-delay"},
    {"speed_scale", "--speed-scale"}, {"upright_tol", "--upright-tol"}};

}  // namespace

int main(int argc, char** argv) { return throwkit::cli::run_tool("throw-sim", argc, argv, body, kFlags); }
