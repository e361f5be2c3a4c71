// Derating: every limit of an arm scaled by a factor in (0, 1] per kind (docs/robot.md,
// "Derating"). One function scales a robot's limits (the URDF's joint speeds and the profile's
// accelerations, jerks and Cartesian limits); every planner takes the scaled ones from it. The
// scale is recorded in the files planned with it (metadata key `limit_scale`, absent = 1).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "throwkit/io/schema.hpp"
#include "throwkit/robot/robot.hpp"

namespace throwkit {

//! The default factor of every kind: no derating.
inline constexpr double kDefaultLimitScale = 1;

//! Factors in (0, 1]. velocity: joint speeds and the Cartesian speeds (translation, rotation);
//! acceleration: joint and Cartesian accelerations; jerk: joint and Cartesian jerks; cartesian:
//! the Cartesian ones only, on top of their kind's factor.
struct LimitScale {
  double velocity = kDefaultLimitScale, acceleration = kDefaultLimitScale, jerk = kDefaultLimitScale,
         cartesian = kDefaultLimitScale;
  bool unit() const { return velocity == 1 && acceleration == 1 && jerk == 1 && cartesian == 1; }
  //! The factor of the Cartesian limits of derivative order 1 (speed), 2 or 3.
  double cartesian_factor(int order) const;
  //! "0.8" when velocity, acceleration and jerk are equal and cartesian is 1, else
  //! "velocity=F,acceleration=F,jerk=F,cartesian=F"; parse_limit_scale reads it back.
  std::string text() const;
  bool operator==(const LimitScale& o) const {
    return velocity == o.velocity && acceleration == o.acceleration && jerk == o.jerk && cartesian == o.cartesian;
  }
};

//! "F" (velocity, acceleration and jerk F) or "KIND=F[,KIND=F...]" with KIND one of velocity,
//! acceleration, jerk, cartesian (a kind not named keeps 1), each F a finite number in (0, 1].
//! Anything else -> ValueError "limit_scale".
LimitScale parse_limit_scale(const std::string& text);

//! Kind by kind the smaller factor of the two.
LimitScale smaller_limit_scale(const LimitScale& a, const LimitScale& b);

//! `rs` with its limits scaled: the URDF's joint speed limits by velocity, the profile's joint
//! accelerations and jerks by acceleration and jerk, its Cartesian limits by their kind's factor
//! times cartesian. Positions are not scaled. A unit scale returns `rs` unchanged.
RobotSetup scale_limits(RobotSetup rs, const LimitScale& scale);

//! The metadata key `limit_scale` (optional) of every kind planned with a scale.
tkb::KeySpec limit_scale_key();
//! Appends `limit_scale` to `meta` unless the scale is 1 (files at full limits stay as before).
void add_limit_scale(std::vector<std::pair<std::string, std::string>>& meta, const LimitScale& scale);
//! A file's recorded scale (absent = 1); a malformed value -> file_error naming `file`.
LimitScale limit_scale_of(const std::vector<std::pair<std::string, std::string>>& meta, const std::string& file);

}  // namespace throwkit
