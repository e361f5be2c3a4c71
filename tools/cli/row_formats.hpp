// The choice table of --format for tools that print rows (csv, jsonl), shared so every tool
// spells, documents and refuses the names alike.
#pragma once

#include "cli/choices.hpp"
#include "throwkit/io/row_writer.hpp"

namespace throwkit::cli {

//! csv, jsonl (throwkit::RowFormat).
const Choices<RowFormat>& row_formats();

}  // namespace throwkit::cli
