// bottle-sim: flight of the two-mass bottle (report §4.2) with an optional release force,
// landing on a floor and the upright / toppled outcome.
#include <getopt.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "throwkit/io/atomic_file.hpp"
#include "throwkit/io/row_writer.hpp"
#include "throwkit/flip/bottle.hpp"
#include "cli/cli.hpp"
#include "throwkit/core/error.hpp"

namespace {

using namespace throwkit;

const cli::Choices<BottleIntegrator> kIntegrators({BottleIntegrator::rk4, BottleIntegrator::dopri},
                                                  integrator_name);
const cli::Choices<bool> kLandingModels({{"impact", false}, {"tilt", true}});  // true: tilt model

void usage(FILE* out, const cli::OutputOptions& std_opts) {
  std::fprintf(out,
      "Usage: bottle-sim [options] (--t-end T | --floor Y)\n"
      "Simulates the planar two-mass bottle (node 1 = gripped top, node 2 = water) from a release\n"
      "state, with an optional constant force on one node, until T or landing on the floor.\n"
      "Prints the final state as CSV (or JSONL); with a floor, the landing outcome.\n\n"
      "Bottle:\n"
      "      --m1 KG              node 1 (top, gripped) mass [0.032]\n"
      "      --m2 KG              node 2 (water) mass [0.173]\n"
      "      --length M           node 1 to node 2 distance [0.20]\n"
      "      --height M           top to base distance along the axis, >= length [0.22]\n"
      "      --radius M           base radius (outline half width) [0.033]\n"
      "      --gravity G          gravity along -y [9.81]\n"
      "Release:\n"
      "      --state x,y,vx,vy,theta,omega\n"
      "                           node 1 position [m] and velocity [m/s], rod angle [rad, or deg\n"
      "                           suffix] and rate [rad/s] [0,0,0.1,2.0,-2.49,-5.0: report Fig. 4.6]\n"
      "      --force Fx,Fy        external force [N] [0,0]\n"
      "      --force-duration S   force acts for t in [0, S) [0.02]\n"
      "      --force-node 1|2     node the force acts on [1]\n"
      "Integration:\n"
      "      --integrator %s   rk4: fixed step; dopri: adaptive Dormand-Prince 5(4) [rk4]\n"
      "      --dt S               RK4 step [0.001]\n"
      "      --rtol R             Dormand-Prince relative tolerance [1e-9]\n"
      "      --atol A             Dormand-Prince absolute tolerance [1e-12]\n"
      "      --t-end T            stop time [s] [none]\n"
      "      --floor Y            floor height [m]: stop when the lowest outline corner reaches it\n"
      "                           (one of --t-end / --floor is required) [none]\n"
      "      --max-time S         with --floor only: give up after S seconds, exit 1 [60]\n"
      "Landing:\n"
      "      --landing-model %s\n"
      "                           impact: inelastic impact about the contact corner, energy check;\n"
      "                           tilt: base down and tilt <= --upright-tol [impact]\n"
      "      --upright-tol A      tilt tolerance for --landing-model tilt [10deg]\n"
      "Output:\n"
      "      --trajectory FILE    CSV t,x,y,theta,vx,vy,omega,com_x,com_y,energy, one row per step\n"
      "      --format F           %s [csv]\n",
      kIntegrators.names().c_str(), kLandingModels.names().c_str(), cli::row_formats().names().c_str());
  std_opts.help(out);
  std::fputs(
      "\n"
      "Output columns: t,x,y,theta,vx,vy,omega,com_x,com_y,energy,work,event,steps,outcome,tilt,\n"
      "contact,omega_after (event t_end|landed|max_time; outcome, tilt [rad], contact base|top and\n"
      "omega_after [rad/s, about the contact corner] only when landed).\n"
      "Exit 0 ok, 1 no landing within --max-time, 2 bad command line (non-finite numbers and\n"
      "physically invalid values included, e.g. --dt 0, --m1 -1, a start below --floor),\n"
      "4 unwritable --trajectory / -o folder or internal error.\n"
      "On an error no --trajectory file is written.\n\n"
      "Example (report Fig. 4.6 with 1 N on node 1 for 20 ms):\n"
      "  bottle-sim --state 0,0,0.1,2.0,-2.49,-5.0 --force 1,0 --t-end 0.7\n",
      out);
}

// CSV of the flight, one row per recorded step, written atomically (no partial file on error).
// Simulates with the trajectory CSV streamed row by row into `path` (atomically: a failed run
// leaves no file), so a long run never holds its steps in memory.
BottleSimResult simulate_with_trajectory(const std::string& path, const BottleParams& p, const BottleState& s0,
                                         const BottleForce& f, BottleSimOptions o) {
  BottleSimResult r;
  write_file_atomic(path, [&](const ByteSink& sink) {
    TextOut out(sink);
    RowWriter rows(out, {"t", "x", "y", "theta", "vx", "vy", "omega", "com_x", "com_y", "energy"});
    o.on_sample = [&](const BottleSample& row) {
      const BottleState& s = row.state;
      const Eigen::Vector2d c = bottle_com(p, s);
      const std::vector<double> v = {row.t, s.x, s.y, s.theta, s.vx, s.vy, s.omega, c.x(), c.y(), bottle_energy(p, s)};
      cli::require_finite("state", {"t", "x", "y", "theta", "vx", "vy", "omega", "com_x", "com_y", "energy"}, v);
      rows.numbers(v);
    };
    r = bottle_simulate(p, s0, f, o);
    out.flush();
  });
  return r;
}

int body(int argc, char** argv) {
  enum {
    kM1 = 256, kM2, kLength, kHeight, kRadius, kGravity, kState, kForce, kForceDuration,
    kForceNode, kIntegrator, kDt, kRtol, kAtol, kTEnd, kFloor, kMaxTime, kUprightTol,
    kLandingModel, kTrajectory, kFormat
  };
  cli::OutputOptions std_opts("write the final-state record to FILE (atomically) [stdout]",
                              "no summary line on stderr", "-");
  cli::OptionParser args("bottle-sim",
                         {{"m1", required_argument, kM1},
                          {"m2", required_argument, kM2},
                          {"length", required_argument, kLength},
                          {"height", required_argument, kHeight},
                          {"radius", required_argument, kRadius},
                          {"gravity", required_argument, kGravity},
                          {"state", required_argument, kState},
                          {"force", required_argument, kForce},
                          {"force-duration", required_argument, kForceDuration},
                          {"force-node", required_argument, kForceNode},
                          {"integrator", required_argument, kIntegrator},
                          {"dt", required_argument, kDt},
                          {"rtol", required_argument, kRtol},
                          {"atol", required_argument, kAtol},
                          {"t-end", required_argument, kTEnd},
                          {"floor", required_argument, kFloor},
                          {"max-time", required_argument, kMaxTime},
                          {"upright-tol", required_argument, kUprightTol},
                          {"landing-model", required_argument, kLandingModel},
                          {"trajectory", required_argument, kTrajectory},
                          {"format", required_argument, kFormat}},
                         {&std_opts}, [&](std::FILE* out) { usage(out, std_opts); });

  BottleParams p;
  BottleState s0 = fig46_release_state();
  BottleForce f;
  f.duration = 0.02;
  BottleSimOptions o;
  double upright_tol = 10.0 * M_PI / 180.0;
  bool tilt_model = false;
  RowFormat format = RowFormat::csv;
  std::string trajectory;

  int c;
  while ((c = args.next(argc, argv)) != -1) {
    const std::string& arg = args.arg();
    switch (c) {
      case kM1: p.m1 = cli::parse_double("--m1", arg); break;
      case kM2: p.m2 = cli::parse_double("--m2", arg); break;
      case kLength: p.length = cli::parse_double("--length", arg); break;
      case kHeight: p.height = cli::parse_double("--height", arg); break;
      case kRadius: p.radius = cli::parse_double("--radius", arg); break;
      case kGravity: p.gravity = cli::parse_double("--gravity", arg); break;
      case kState: {
        const auto v = cli::parse_list_with_angles("--state", arg, 6, 4);
        s0.x = v[0]; s0.y = v[1]; s0.vx = v[2]; s0.vy = v[3]; s0.theta = v[4]; s0.omega = v[5];
        break;
      }
      case kForce: {
        const auto v = cli::parse_list("--force", arg, 2);
        f.fx = v[0]; f.fy = v[1];
        break;
      }
      case kForceDuration: f.duration = cli::parse_double("--force-duration", arg); break;
      case kForceNode: f.node = static_cast<int>(cli::parse_int("--force-node", arg, 1, 2)); break;
      case kIntegrator: o.integrator = kIntegrators.parse("--integrator", arg); break;
      case kDt: o.dt = cli::parse_double("--dt", arg); break;
      case kRtol: o.rtol = cli::parse_double("--rtol", arg); break;
      case kAtol: o.atol = cli::parse_double("--atol", arg); break;
      case kTEnd: o.t_end = cli::parse_double("--t-end", arg); break;
      case kFloor: o.floor = cli::parse_double("--floor", arg); break;
      case kMaxTime: o.max_time = cli::parse_double("--max-time", arg); break;
      case kUprightTol: upright_tol = cli::parse_angle("--upright-tol", arg); break;
      case kLandingModel: tilt_model = kLandingModels.parse("--landing-model", arg); break;
      case kTrajectory: trajectory = cli::output_path("--trajectory", arg); break;
      case kFormat: format = cli::row_formats().parse("--format", arg); break;
    }
  }
  if (args.done()) return 0;
  cli::no_more_arguments(argc, argv);
  const std::string& output = std_opts.output;
  if (!(upright_tol >= 0 && upright_tol <= M_PI))
    throw usage_error("--upright-tol: tilt tolerance must be in [0, 180deg], got " + format_double(upright_tol) + " rad");

  // Refuse unwritable outputs before simulating (exit 4, as every tool).
  cli::check_outputs({{"--trajectory", trajectory}, {"-o", output}}, {});
  if (!trajectory.empty()) require_writable_folder(trajectory);
  if (output != "-") require_writable_folder(output);
  const BottleSimResult r =
      trajectory.empty() ? bottle_simulate(p, s0, f, o) : simulate_with_trajectory(trajectory, p, s0, f, o);

  const BottleState& s = r.final.state;
  const Eigen::Vector2d com = bottle_com(p, s);
  const bool landed = r.event == BottleEvent::landed;
  BottleLanding land;
  if (landed) {
    land = bottle_landing(p, s);
    if (tilt_model) land.outcome = bottle_tilt_outcome(s, p, upright_tol);
  }
  const std::string outcome = landed ? to_string(land.outcome) : "";
  const std::string contact = landed ? (land.base_contact ? "base" : "top") : "";
  const auto text_or_none = [&](const std::string& t) { return landed ? Cell::of_text(t) : Cell(); };
  const auto number_or_none = [&](double v) { return landed ? Cell(v) : Cell(); };
  cli::require_finite("state", {"t", "x", "y", "theta", "vx", "vy", "omega", "com_x", "com_y", "energy", "work"},
                      {r.final.t, s.x, s.y, s.theta, s.vx, s.vy, s.omega, com.x(), com.y(), bottle_energy(p, s),
                       r.final.work});
  if (landed) cli::require_finite("state", {"tilt", "omega_after"}, {land.tilt, land.omega_after});
  write_file_atomic(output, [&](const ByteSink& sink) {
    TextOut out(sink);
    RowWriter record(out,
                     {"t", "x", "y", "theta", "vx", "vy", "omega", "com_x", "com_y", "energy", "work", "event",
                      "steps", "outcome", "tilt", "contact", "omega_after"},
                     format);
    record.row({r.final.t, s.x, s.y, s.theta, s.vx, s.vy, s.omega, com.x(), com.y(), bottle_energy(p, s),
                r.final.work, Cell::of_text(to_string(r.event)), Cell::of_integer(r.steps), text_or_none(outcome),
                number_or_none(land.tilt), text_or_none(contact), number_or_none(land.omega_after)});
    out.flush();
  });
  if (!std_opts.quiet) {
    if (landed)
      std::fprintf(stderr, "bottle-sim: landed at t = %.6g s, %s (tilt %.3g deg, %s contact)\n",
                   r.final.t, outcome.c_str(), land.tilt * 180.0 / M_PI, contact.c_str());
    else
      std::fprintf(stderr, "bottle-sim: %s at t = %.6g s, omega = %.9g rad/s\n", to_string(r.event),
                   r.final.t, s.omega);
  }
  if (r.event == BottleEvent::max_time) {
    std::fprintf(stderr, "bottle-sim: no landing within --max-time %.6g s\n", o.max_time);
    return 1;
  }
  return 0;
}

// Library quantity -> the flag that sets it.
const cli::FieldFlags kFlags = {
    {"m1", "--m1"},         {"m2", "--m2"},           {"length", "--length"},
    {"height", "--height"}, {"radius", "--radius"},   {"gravity", "--gravity"},
    {"state", "--state"},   {"force", "--force"},     {"force_duration", "--force-duration"},
    {"force_node", "--force-node"}, {"dt", "--dt"},   {"rtol", "--rtol"},
    {"atol", "--atol"},     {"t_end", "--t-end"},     {"floor", "--floor"},
    {"max_time", "--max-time"}, {"stop", "--t-end/--floor"}};

}  // namespace

int main(int argc, char** argv) { return throwkit::cli::run_tool("bottle-sim", argc, argv, body, kFlags); }
