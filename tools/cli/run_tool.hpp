// A tool's main(): runs its body and turns every error into one line on stderr and the exit
// status of the rule (README "Exit status"), naming the flag of a bad library quantity.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace throwkit::cli {

//! Which flag sets which library quantity (ValueError::field(), e.g. {"dt", "--dt"}).
using FieldFlags = std::vector<std::pair<std::string, std::string>>;

//! Joins argv with spaces (for the `command` metadata key).
std::string command_line(int argc, char** argv);

//! Runs body(argc, argv) and turns exceptions into "NAME: message" on stderr plus the mapped
//! exit status. A ValueError whose field is in `flags` reads "NAME: FLAG: message". Control
//! bytes in the message (e.g. from a binary input file) are printed as '?' so the message stays
//! one line; flushes and closes stdout, reporting a failed close (full disk) as exit 4 with
//! one line of its own, or none when the failure was already reported.
int run_tool(const char* name, int argc, char** argv, int (*body)(int, char**), const FieldFlags& flags = {});

}  // namespace throwkit::cli
