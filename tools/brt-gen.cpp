// brt-gen: backward reachable tube of a planar point mass (report §1.1) into a BRT .tkb file.
#include <getopt.h>

#include <cstdio>
#include <string>

#include "throwkit/io/atomic_file.hpp"
#include "throwkit/brt/brt.hpp"
#include "throwkit/brt/brt_file.hpp"
#include "cli/cli.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/progress.hpp"

namespace {

using throwkit::usage_error;
namespace brt = throwkit::brt;
namespace cli = throwkit::cli;

void usage(std::FILE* out, const cli::OutputOptions& std_opts) {
  std::fputs(
      "Usage: brt-gen -o FILE [options]\n"
      "Backward reachable tube: for every landing velocity on the grid, fly a point mass\n"
      "backward from a landing at the origin and store the states every DT seconds as rows\n"
      "dist, dz, v_r, v_z, flight_time, land_vr, land_vz (array 'states' of a BRT .tkb file).\n"
      "\n"
      "      --land-vr GRID       landing horizontal speeds START:STEP:STOP [m/s], > 0\n"
      "                           [0.1:0.05:4]\n"
      "      --land-vz GRID       landing vertical speeds START:STEP:STOP [m/s], < 0\n"
      "                           [-8:0.05:-0.5]\n"
      "      --horizon T          longest flight time [s] [2.0]\n"
      "      --dt DT              flight-time sampling; stores t = DT, 2 DT, ... <= T [s] [0.04]\n"
      "      --gravity G          gravitational acceleration [m/s^2] [9.81]\n"
      "      --drag K             quadratic air drag a = -g z - K|v|v [1/m]; 0 = gravity only,\n"
      "                           exact closed form; > 0 = adaptive RK4 [0]\n"
      "      --dz-range MIN:MAX   keep states with dz = z_release - z_landing in [MIN, MAX] [m]\n"
      "                           [no filter]\n"
      "      --pitch-range MIN:MAX  keep pitch atan2(v_z, v_r) in [MIN, MAX]; radians, or with\n"
      "                           a 'deg' suffix (e.g. 0:60deg) [no filter]\n"
      "      --vmax V             keep release speeds hypot(v_r, v_z) <= V [m/s] [no filter]\n"
      "      --max-memory SIZE    refuse grids needing more memory; bytes or K/M/G suffix [4G]\n",
      out);
  std_opts.help(out);
  std::fputs(
      "\n"
      "Exit status: 0 written; 1 no state passes the filters (nothing written); 2 bad command\n"
      "line (unknown option, malformed number or grid, step <= 0, STOP < START, nan, a value out\n"
      "of its range such as --horizon <= 0 or --drag < 0, grid above --max-memory; nothing\n"
      "written); 4 write failure.\n"
      "\n"
      "Example:\n"
      "  brt-gen -o brt.tkb --vmax 2.0 --pitch-range 0:75deg && tk-info brt.tkb\n",
      out);
}

brt::Interval parse_interval(const std::string& opt, const std::string& text, bool angle) {
  const auto [lo, hi] = cli::parse_interval(opt, text, angle);
  return brt::Interval{lo, hi};
}

int body(int argc, char** argv) {
  enum { kLandVr = 1000, kLandVz, kHorizon, kDt, kGravity, kDrag, kDz, kPitch, kVmax, kMem };
  cli::OutputOptions std_opts("output .tkb file, '-' = stdout (required)", "no progress bar or summary line on stderr");
  cli::OptionParser args("brt-gen",
                         {{"land-vr", required_argument, kLandVr}, {"land-vz", required_argument, kLandVz},
                          {"horizon", required_argument, kHorizon}, {"dt", required_argument, kDt},
                          {"gravity", required_argument, kGravity}, {"drag", required_argument, kDrag},
                          {"dz-range", required_argument, kDz}, {"pitch-range", required_argument, kPitch},
                          {"vmax", required_argument, kVmax}, {"max-memory", required_argument, kMem}},
                         {&std_opts}, [&](std::FILE* out) { usage(out, std_opts); });

  brt::Params p;
  int c;
  while ((c = args.next(argc, argv)) != -1) {
    const std::string& arg = args.arg();
    switch (c) {
      case kLandVr: p.land_vr = cli::parse_range("--land-vr", arg); break;
      case kLandVz: p.land_vz = cli::parse_range("--land-vz", arg); break;
      case kHorizon: p.horizon = cli::parse_double("--horizon", arg); break;
      case kDt: p.dt = cli::parse_double("--dt", arg); break;
      case kGravity: p.gravity = cli::parse_double("--gravity", arg); break;
      case kDrag: p.drag = cli::parse_double("--drag", arg); break;
      case kDz: p.dz_range = parse_interval("--dz-range", arg, false); break;
      case kPitch: {
        const auto pitch = parse_interval("--pitch-range", arg, true);
        cli::require_angles_within("--pitch-range", pitch.min, pitch.max, M_PI / 2);
        p.pitch_range = pitch;
        break;
      }
      case kVmax: p.vmax = cli::parse_double("--vmax", arg); break;
      case kMem: p.max_memory = cli::parse_size("--max-memory", arg); break;
    }
  }
  if (args.done()) return 0;
  cli::no_more_arguments(argc, argv);
  const std::string& output = std_opts.output;
  if (output.empty()) throw usage_error("missing -o FILE (see --help)");
  cli::refuse_binary_to_terminal("-o", output, "a BRT .tkb file");

  throwkit::require_writable_folder(output);  // before the work, not after it
  // A bar with ETA on a terminal once the run has taken a second; silent otherwise.
  throwkit::Progress progress("brt-gen", !std_opts.quiet && throwkit::stderr_is_terminal());
  // generate() validates and checks memory before any work.
  const brt::Result r = brt::generate(p, [&](long done, long total) {
    if (done == 1) progress.start("landing velocities", static_cast<uint64_t>(total));
    progress.add(1);
  });
  progress.finish();
  if (r.rows == 0) {
    std::fprintf(stderr, "brt-gen: no state passes the filters (%ld generated); nothing written\n",
                 r.generated);
    return static_cast<int>(throwkit::Exit::no_solution);
  }
  brt::make_writer(p, r, cli::command_line(argc, argv)).write(output);
  if (!std_opts.quiet) {
    std::fprintf(stderr, "brt-gen: %ld states of %ld (%ld landing velocities x %ld samples, %s",
                 r.rows, r.generated, r.landings, r.samples,
                 p.drag > 0 ? "drag, RK4" : "gravity only, closed form");
    if (r.truncated) std::fprintf(stderr, ", %ld trajectories cut at blow-up", r.truncated);
    std::fprintf(stderr, ") -> %s\n", output == "-" ? "stdout" : output.c_str());
  }
  return 0;
}

// Library quantity -> the flag that sets it, for "--dt: time step dt must be > 0 [s], got 0".
const throwkit::cli::FieldFlags kFlags = {
    {"land_vr", "--land-vr"}, {"land_vz", "--land-vz"}, {"horizon", "--horizon"},   {"dt", "--dt"},
    {"gravity", "--gravity"}, {"drag", "--drag"},       {"dz_range", "--dz-range"}, {"pitch_range", "--pitch-range"},
    {"vmax", "--vmax"},       {"max_memory", "--max-memory"}};

}  // namespace

int main(int argc, char** argv) { return throwkit::cli::run_tool("brt-gen", argc, argv, body, kFlags); }
