#include "throwkit/sim/simresult_schema.hpp"

#include "throwkit/io/provenance.hpp"

namespace throwkit::sim {

namespace {

tkb::Schema make() {
  using tkb::MetaType;
  const std::vector<tkb::ArraySpec> arrays = {
      {"results", tkb::DType::f64, 2, "[N, 54]", {},
       "throw-sim's CSV columns (docs/sim.md), `first_hit` as a code (0 none, 1 box_floor, 2 box_wall, 3 "
       "ground, 4 the mount or an obstacle), `settled`, `in_box`, `breach`, `hit_arm`, `arm_contact` and `upright` as 0/1 (`upright` and "
       "`tilt_deg` NaN for a ball), `arm_contact_geom1`/`2` as MuJoCo geom ids (-1: none; the CSV names them)",
       "", "one row per simulated trial, in (throw, trial) order"},
  };
  const std::vector<tkb::KeySpec> keys = {
      {"trajectory", MetaType::text, "", "the TRAJECTORY file simulated, path as given"},
      {"trajectory_sha256", MetaType::sha256, "", "SHA-256 of its content"},
      {"timestep", MetaType::real, "s", "simulation step"},
      {"flipset", MetaType::text, "", "bottle flips: the FLIPSET they were planned from, path as given",
       tkb::Presence::optional},
      {"flipset_sha256", MetaType::sha256, "", "bottle flips: SHA-256 of the FLIPSET", tkb::Presence::optional},
      {"box_size", MetaType::list, "m", "inner x, y size and depth of the box (a ball's scene; a bottle has none)"},
      {"ground_z", MetaType::real, "m", "ground plane height (a bottle's landing surface, the FLIPSET's land_z)"},
      {"mount", MetaType::choice, "", "the block under the base (none when the ground is the base plane)",
       tkb::Presence::optional, {"pedestal", "table"}},
      {"mount_size", MetaType::list, "m", "x, y extent of the mount block", tkb::Presence::optional},
      {"obstacles", MetaType::integer, "", "obstacle boxes in the scene", tkb::Presence::optional},
      {"geoms", MetaType::text, "", "the MuJoCo geoms' names by id, comma-separated (`arm_contact_geom1`/`2` index it)",
       tkb::Presence::optional},
      {"object", MetaType::text, "", "what was thrown: `ball`, or `bottle m1=... m2=... length=... height=... "
                                      "radius=...` [kg, m] (flip-solve's, from its FLIPSET)"},
      {"object_radius", MetaType::real, "m", "ball radius (a bottle: its radius)"},
      {"object_mass", MetaType::real, "kg", "ball mass (a bottle: m1 + m2)"},
      {"upright_tol", MetaType::real, "rad", "a bottle at rest within this of the downward vertical is upright"},
      {"friction", MetaType::list, "", "sliding, torsional, rolling friction of every geom"},
      {"solref", MetaType::list, "", "contact time constant [s] and damping ratio"},
      {"solimp", MetaType::list, "", "contact impedance d0, dwidth, width [m]"},
      {"condim", MetaType::integer, "", "contact dimensionality"},
      {"finger_speed", MetaType::real, "m/s", "opening speed of each finger"},
      {"gripper_delay", MetaType::real, "s", "open command to the fingers moving"},
      {"release_delay", MetaType::real, "s", "open command lead before the trajectory's gripper time"},
      {"speed_scale", MetaType::real, "", "trajectory playback rate"},
      {"trials", MetaType::integer, "", "trials per throw"},
      {"release_jitter", MetaType::real, "s", "standard deviation of the open command time"},
      {"speed_noise", MetaType::real, "", "standard deviation of the relative playback rate"},
      {"seed", MetaType::integer, "", "random seed of the trials"},
      {"count", MetaType::integer, "", "rows of `results`"},
      {"in_box", MetaType::integer, "", "rows with `in_box` = 1"},
      {"upright", MetaType::integer, "", "rows with `upright` = 1"},
  };
  return tkb::schema_with_provenance(kKindSimresult, true, arrays, keys);
}

}  // namespace

const tkb::Schema& simresult_schema() {
  static const tkb::Schema s = make();
  return s;
}

}  // namespace throwkit::sim
