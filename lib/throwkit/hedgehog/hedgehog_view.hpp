// A hedgehog read in place: the arrays an online query needs, as pointers into memory someone
// else owns (a mapped HEDGEHOG file, see map_hedgehog, or a Hedgehog's vectors). Copying a
// 7 MB hedgehog into fresh vectors costs a one-target query more than all its matching.
#pragma once

#include <cstdint>

#include "throwkit/hedgehog/hedgehog_grid.hpp"

namespace throwkit {

//! Non-owning; the owner must outlive the view. Slots are (position cell, direction, k) in C order.
struct HedgehogView {
  HedgehogGrid grid;
  int keep = 1;
  int dof = 0;
  int64_t slots = 0;                  //!< grid cells x keep
  int64_t configs_count = 0;          //!< M, rows of configs and tip_pos
  const double* vmax = nullptr;       //!< [slots] best speed [m/s]; 0 in an empty slot
  const int32_t* config_row = nullptr;  //!< [slots] row of configs, -1 for an empty slot
  const double* dq_max = nullptr;     //!< [slots x dof] joint velocity reaching vmax [rad/s]
  const double* configs = nullptr;    //!< [M x dof] joint positions [rad]
  const double* tip_pos = nullptr;    //!< [M x 3] tip positions [m]
};

}  // namespace throwkit
