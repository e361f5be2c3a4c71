// The SIMRESULT kind's schema (io/schema.hpp): one row per simulated trial of throw-sim, and the
// scene and trial settings of the run. simresult_file writes by it; docs/FORMAT.md
// "## SIMRESULT" is generated from it.
#pragma once

#include "throwkit/io/schema.hpp"

namespace throwkit::sim {

inline constexpr const char* kKindSimresult = "SIMRESULT";

//! The SIMRESULT schema.
const tkb::Schema& simresult_schema();

}  // namespace throwkit::sim
