// hedgehog-build: builds a velocity hedgehog (report Alg. 1 / Alg. 3) into a HEDGEHOG .tkb file,
// or merges the shards of one build. Options -> lib (hedgehog_build, hedgehog_file) -> exit code.
#include <getopt.h>

#include <chrono>
#include <set>
#include <cstdio>
#include <string>
#include <vector>

#include "throwkit/io/atomic_file.hpp"
#include "cli/streams.hpp"
#include "cli/cli.hpp"
#include "cli/scene_options.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/hedgehog/hedgehog_build.hpp"
#include "throwkit/hedgehog/hedgehog_file.hpp"
#include "throwkit/core/interrupt.hpp"
#include "throwkit/core/progress.hpp"
#include "throwkit/robot/robot.hpp"
#include "throwkit/scene/scene.hpp"

namespace {

using namespace throwkit;

const cli::Choices<HedgehogKind> kKinds({HedgehogKind::fixed, HedgehogKind::mobile}, kind_name);
const cli::Choices<SvJacobian> kSvJacobians({SvJacobian::full, SvJacobian::linear}, sv_jacobian_name);
const cli::Choices<Binning> kBinnings({Binning::nearest, Binning::tolerance}, binning_name);
const cli::Choices<HedgehogLp> kLps({HedgehogLp::pinv, HedgehogLp::full}, lp_name);

void usage(FILE* out, const cli::OutputOptions& std_opts, const cli::SceneOptions& scene_opts) {
  std::fprintf(out,
      "Usage: hedgehog-build [OPTIONS] -o OUT.tkb\n"
      "       hedgehog-build --merge A.tkb B.tkb ... -o OUT.tkb\n"
      "Builds a velocity hedgehog: for every key cell (d, z, phi, gamma) the joint configurations\n"
      "with the highest tip speed along the cell's direction (docs/hedgehog.md).\n"
      "\n"
      "Robot:\n");
  cli::RobotOptions::help(out);
  std::fprintf(out,
      "Keys (inclusive START:STEP:STOP; angles take a 'deg' suffix, else radians):\n"
      "      --kind %s fixed: D x Z x PHI x GAMMA; mobile: Z x PHI x GAMMA [fixed]\n"
      "      --d RANGE           distance from the first joint's axis [m] [0:0.05:1.2]\n"
      "      --z RANGE           tip height [m] [0:0.05:1.2]\n"
      "      --phi RANGE         yaw relative to the outward radial direction [-90:15:90deg]\n"
      "      --gamma RANGE       pitch [20:5:70deg]\n"
      "Joint mesh:\n"
      "      --dq RAD            mesh step [0.3]\n"
      "      --joint-margin RAD  keep the mesh this far inside each position limit [0]\n"
      "      --mesh-joints LIST  1-based joints to mesh, e.g. 2,3,4,5,6 [automatic: the joints\n"
      "                          that move the tip, except a vertical first joint]\n"
      "      --sv-min X          drop configurations whose Jacobian has a singular value below X\n"
      "                          [0.1]\n"
      "      --sv-jacobian %s\n"
      "                          full: the 6 x n geometric Jacobian (the report's filter);\n"
      "                          linear: only its 3 x n linear-velocity rows [full]\n"
      "      --bin %s\n"
      "                          nearest: each tip in its closest (d, z) cell; tolerance: cells\n"
      "                          with |z - Z| < tol and |d - D| < tol (the report's) [tolerance]\n"
      "      --tol M             tolerance of --bin tolerance [m] [0.01]\n"
      "Speed:\n"
      "      --lp %s      pinv: dq = s J+ u (the report's LP); full: any dq with\n"
      "                          Jv dq = s u inside the joint-speed box [full]\n"
      "      --no-cartesian-limit\n"
      "                          do not cap vmax at the profile's Cartesian speed [capped]\n"
      "      --keep K            best configurations kept per cell: more alternatives for the\n"
      "                          query and throw-plan [4]\n"
      "      --speed-limits M    stoppable: a meshed joint's speed is at most\n"
      "                          sqrt(2 ddq_max d), d the distance to its nearer position\n"
      "                          limit (the arm reaches and brakes from every stored speed;\n"
      "                          the profile's joint_acceleration_max); constant: dq_max,\n"
      "                          the report's model [stoppable]\n"
      "      --no-accel-cap      keep vmax where the tip's own acceleration at release (J'(q) q',\n"
      "                          growing with the speed squared) breaks the profile's Cartesian\n"
      "                          acceleration limits [capped to them]\n",
      kKinds.names().c_str(), kSvJacobians.names().c_str(), kBinnings.names().c_str(), kLps.names().c_str());
  cli::LimitScaleOption::help(out);
  std::fputs("                           (recorded as limit_scale; vmax from the derated joint speeds,\n"
             "                           accelerations and Cartesian speed cap)\n"
             "Scene (configurations within the clearance of the mount, at any turn of joint 1, or of\n"
             "the arm itself are left out):\n", out);
  scene_opts.help(out);
  std::fputs("Run:\n", out);
  cli::ThreadsOption::help(out);
  std::fprintf(out,
      "      --shard K/N         build only part K of N (1-based) of the mesh [1/1]\n"
      "      --merge             merge the shard files given as arguments\n"
      "      --max-memory SIZE   refuse builds whose memory estimate exceeds SIZE (k, M, G) [4G]\n");
  std_opts.help(out);
  std::fprintf(out,
      "\n"
      "Exit status: 0 written; 1 no configuration lands in the grid (nothing written); 2 bad\n"
      "command line (unknown option, malformed or non-finite number, empty grid, --dq <= 0, shard\n"
      "out of range, build above --max-memory); 3 bad input (missing or malformed URDF or limits\n"
      "profile, unknown link, merge inputs missing, not HEDGEHOG files, corrupted or mismatched);\n"
      "4 write failure. On any error nothing is written.\n"
      "\n"
      "Example:\n"
      "  hedgehog-build --bin tolerance --tol 0.01 --no-cartesian-limit -o hedgehog.tkb\n"
      "  hedgehog-build --shard 1/2 -o s1.tkb && hedgehog-build --shard 2/2 -o s2.tkb &&\n"
      "    hedgehog-build --merge s1.tkb s2.tkb -o hedgehog.tkb\n");
}

GridAxis axis_of(const cli::Range& r) { return GridAxis{r.start, r.step, r.count()}; }

enum Opt {
  kKind = 1000, kD, kZ, kPhi, kGamma, kDq, kMargin, kMeshJoints, kSvMin, kSvJacobian,
  kBin, kTol, kLp, kNoCart, kKeep, kShard, kMerge, kMaxMem, kSpeedLimits, kNoAccelCap
};

int body(int argc, char** argv) {
  cli::RobotOptions robot_opts;
  cli::LimitScaleOption scale_opt;
  cli::ThreadsOption threads;
  cli::SceneOptions scene_opts(false);
  cli::OutputOptions std_opts("output .tkb ('-' = stdout) [required]", "no progress bar or summary");
  cli::OptionParser args(
      "hedgehog-build",
      {{"kind", required_argument, kKind},       {"d", required_argument, kD},
       {"z", required_argument, kZ},             {"phi", required_argument, kPhi},
       {"gamma", required_argument, kGamma},     {"dq", required_argument, kDq},
       {"joint-margin", required_argument, kMargin},
       {"mesh-joints", required_argument, kMeshJoints},
       {"sv-min", required_argument, kSvMin},    {"sv-jacobian", required_argument, kSvJacobian},
       {"bin", required_argument, kBin},         {"tol", required_argument, kTol},
       {"lp", required_argument, kLp},           {"no-cartesian-limit", no_argument, kNoCart},
       {"keep", required_argument, kKeep},       {"shard", required_argument, kShard},
       {"merge", no_argument, kMerge},           {"max-memory", required_argument, kMaxMem},
       {"speed-limits", required_argument, kSpeedLimits},
       {"no-accel-cap", no_argument, kNoAccelCap}},
      {&robot_opts, &scale_opt, &scene_opts, &threads, &std_opts}, [&](std::FILE* out) { usage(out, std_opts, scene_opts); });

  HedgehogOptions opt;
  // the tool's defaults (docs/hedgehog.md): speeds the arm can reach and brake from, the report's
  // tolerance binning, and four configurations per cell (more throws for throw-plan to try)
  opt.stoppable = true;
  opt.bin = Binning::tolerance;
  opt.keep = 4;
  opt.scene = true;
  opt.accel_cap = true;
  opt.grid.d = axis_of(cli::parse_range("--d", "0:0.05:1.2"));
  opt.grid.z = axis_of(cli::parse_range("--z", "0:0.05:1.2"));
  opt.grid.phi = axis_of(cli::parse_range("--phi", "-90:15:90deg", true));
  opt.grid.gamma = axis_of(cli::parse_range("--gamma", "20:5:70deg", true));
  bool merge = false, d_given = false;
  uint64_t max_memory = 4ull << 30;

  std::set<int> given;  // the tool's own options seen, to refuse those a --merge ignores
  int c;
  while ((c = args.next(argc, argv)) != -1) {
    const std::string& arg = args.arg();
    given.insert(c);
    switch (c) {
      case kKind: opt.grid.kind = kKinds.parse("--kind", arg); break;
      case kD: opt.grid.d = axis_of(cli::parse_range("--d", arg)); d_given = true; break;
      case kZ: opt.grid.z = axis_of(cli::parse_range("--z", arg)); break;
      case kPhi: opt.grid.phi = axis_of(cli::parse_range("--phi", arg, true)); break;
      case kGamma: opt.grid.gamma = axis_of(cli::parse_range("--gamma", arg, true)); break;
      case kDq: opt.dq = cli::parse_double("--dq", arg); break;
      case kMargin: opt.joint_margin = cli::parse_double("--joint-margin", arg); break;
      case kMeshJoints:
        opt.mesh_joints.clear();
        for (int j : cli::parse_joint_list("--mesh-joints", arg, 32)) opt.mesh_joints.push_back(j - 1);
        break;
      case kSvMin: opt.sv_min = cli::parse_double("--sv-min", arg); break;
      case kSvJacobian: opt.sv_jacobian = kSvJacobians.parse("--sv-jacobian", arg); break;
      case kBin: opt.bin = kBinnings.parse("--bin", arg); break;
      case kTol: opt.tol = cli::parse_double("--tol", arg); break;
      case kLp: opt.lp = kLps.parse("--lp", arg); break;
      case kNoCart: opt.cartesian_limit = false; break;
      case kSpeedLimits:
        if (arg != "stoppable" && arg != "constant")
          throw usage_error("--speed-limits: '" + arg + "' is not one of stoppable, constant");
        opt.stoppable = arg == "stoppable";
        break;
      case kNoAccelCap: opt.accel_cap = false; break;
      case kKeep: opt.keep = static_cast<int>(cli::parse_int("--keep", arg, 1, 1000)); break;
      case kShard: {
        const auto slash = arg.find('/');
        if (slash == std::string::npos) throw usage_error("--shard: '" + arg + "' is not K/N");
        opt.shard = static_cast<int>(cli::parse_int("--shard", arg.substr(0, slash), -1000000, 1000000));
        opt.shards = static_cast<int>(cli::parse_int("--shard", arg.substr(slash + 1), -1000000, 1000000));
        if (opt.shards < 1 || opt.shard < 1 || opt.shard > opt.shards)
          throw usage_error("--shard: " + arg + " is out of range (need 1 <= K <= N)");
        break;
      }
      case kMerge: merge = true; break;
      case kMaxMem: max_memory = cli::parse_size("--max-memory", arg); break;
    }
  }
  if (args.done()) return 0;
  opt.threads = threads.threads;
  {
    const scene::Scene sc = scene_opts.scene();
    opt.scene = scene_opts.enabled;
    opt.mount = sc.mount;
    opt.clearance = sc.clearance;
    opt.arm_shapes = scene_opts.collision_shapes();
    opt.collision_file = scene_opts.collision_file;
    if (opt.scene) scene::check_scene(sc, 0);
  }
  const std::string& out = std_opts.output;
  const bool quiet = std_opts.quiet;
  if (out.empty()) throw usage_error("missing -o FILE (see --help)");
  cli::refuse_binary_to_terminal("-o", out, "a HEDGEHOG .tkb file");
  cli::require_angles_within("--phi", opt.grid.phi.start, opt.grid.phi.value(opt.grid.phi.count - 1), M_PI);
  cli::require_angles_within("--gamma", opt.grid.gamma.start, opt.grid.gamma.value(opt.grid.gamma.count - 1), M_PI / 2);
  if (merge) {
    // A merge copies the shards' grid and mesh: options that set them would do nothing.
    const std::pair<int, const char*> built[] = {{kKind, "--kind"}, {kD, "--d"}, {kZ, "--z"}, {kPhi, "--phi"},
                                                 {kGamma, "--gamma"}, {kDq, "--dq"}, {kMargin, "--joint-margin"},
                                                 {kMeshJoints, "--mesh-joints"}, {kSvMin, "--sv-min"},
                                                 {kShard, "--shard"}, {kSpeedLimits, "--speed-limits"}};
    for (const auto& [code, flag] : built)
      if (given.count(code)) throw usage_error(std::string(flag) + ": has no effect with --merge (the shards carry it)");
    if (!scale_opt.scale.unit()) throw usage_error("--limit-scale: has no effect with --merge (the shards carry it)");
  }
  if (opt.grid.kind == HedgehogKind::mobile && d_given) throw usage_error("--d: the mobile kind has no d key");
  require_writable_folder(out);  // before a build that may take minutes, not after it
  interrupt::install_handlers();
  const std::string command = cli::command_line(argc, argv);

  if (merge) {
    std::vector<std::string> inputs(argv + optind, argv + argc);
    if (inputs.empty()) throw usage_error("--merge: give the shard files to merge");
    std::vector<cli::NamedPath> shards;
    for (const std::string& f : inputs) shards.emplace_back("--merge", f);
    cli::check_outputs({{"-o", out}}, shards);
    HedgehogFile merged = merge_hedgehog_files(inputs);
    merged.meta.emplace_back("command", command);
    write_hedgehog(out, merged.hedgehog, merged.meta, merged.joint_names);
    if (!quiet) std::fprintf(stderr, "hedgehog-build: merged %zu shards into %s\n", inputs.size(), out.c_str());
    return 0;
  }
  cli::no_more_arguments(argc, argv);

  const RobotSetup loaded = scale_opt.apply(robot_opts.load());  // derated by --limit-scale
  const RobotModel& robot = loaded.robot;
  cli::check_outputs({{"-o", out}}, {{"--robot", robot.urdf_path()}, {"--limits", loaded.limits_path}});

  const HedgehogSetup setup = prepare_hedgehog(robot, loaded.profile, opt);
  if (setup.memory_estimate > max_memory)
    throw usage_error("the build needs about " + cli::human_bytes(static_cast<double>(setup.memory_estimate)) + " of memory, more than --max-memory " +
                      cli::human_bytes(static_cast<double>(max_memory)) + " (raise --max-memory, use --shard or a coarser --dq)");
  Metadata meta = hedgehog_metadata(opt, setup, robot, loaded.limits_path, command);
  add_limit_scale(meta, scale_opt.scale);

  const auto t0 = std::chrono::steady_clock::now();
  Progress progress("hedgehog-build", !quiet && stderr_is_terminal());
  const Hedgehog h = build_hedgehog(setup, opt, &progress);
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (opt.shards == 1 && h.config_mesh.empty())
    throw Error(Exit::no_solution, "no configuration of the mesh lands in the grid and passes --sv-min");
  write_hedgehog(out, h, meta, robot.joint_names());
  if (!quiet)
    std::fprintf(stderr,
                 "hedgehog-build: %s: mesh %lld (shard %lld), binned %lld, used %lld, %lld cells x directions, "
                 "%lld LP solves, %lld configs, %.2f s\n",
                 out.c_str(), static_cast<long long>(h.counts.mesh), static_cast<long long>(h.counts.shard_mesh),
                 static_cast<long long>(h.counts.binned), static_cast<long long>(h.counts.used),
                 static_cast<long long>(h.vmax.size()), static_cast<long long>(h.counts.solves),
                 static_cast<long long>(h.config_mesh.size()), seconds);
  return 0;
}

// Library quantity -> the flag that sets it.
const cli::FieldFlags kFlags = {
    {"dq", "--dq"},         {"joint_margin", "--joint-margin"}, {"mesh_joints", "--mesh-joints"},
    {"tol", "--tol"},       {"keep", "--keep"},                 {"shard", "--shard"},
    {"sv_min", "--sv-min"}, {"hedgehog_grid", "--d/--z/--phi/--gamma"}, {"merge_inputs", "--merge"},
    {"mount_size", "--pedestal-size"}, {"clearance", "--clearance"}};

}  // namespace

int main(int argc, char** argv) { return throwkit::cli::run_tool("hedgehog-build", argc, argv, body, kFlags); }
