// The schemas of every .tkb kind the tools know, looked up by a file's kind (tk-dump's key
// columns come from the array's schema).
#pragma once

#include <string>

#include "throwkit/io/schema.hpp"

namespace throwkit::cli {

//! The schema of KIND ("BRT", "HEDGEHOG", ...); nullptr for a kind no tool writes.
const tkb::Schema* schema_of_kind(const std::string& kind);

}  // namespace throwkit::cli
