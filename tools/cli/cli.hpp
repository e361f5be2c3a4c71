// The command-line layer of the tools, one concept per header: strict value parsers, the
// getopt wrapper, choice tables, the option parser and the shared option groups, and the
// wrapper that ends a tool with one line on stderr and the exit status of the rule.
#pragma once

#include "cli/choices.hpp"
#include "cli/finite.hpp"
#include "cli/getopt.hpp"
#include "cli/option_groups.hpp"
#include "cli/option_parser.hpp"
#include "cli/parse.hpp"
#include "cli/row_formats.hpp"
#include "cli/run_tool.hpp"
#include "cli/streams.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/grid_axis.hpp"
#include "throwkit/core/version.hpp"

namespace throwkit::cli {

using throwkit::format_double;
using throwkit::human_bytes;
using throwkit::version;

}  // namespace throwkit::cli
