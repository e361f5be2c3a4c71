// Outputs and standard streams: one output per stream, no binary to a terminal, never an
// output over one of the inputs.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace throwkit::cli {

//! Throws usage_error (exit 2) when two of the named outputs ({flag, path}; "-" is standard
//! output, "" not given) are the same stream: "--flipset and -o both write to standard output".
void require_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

//! Throws usage_error when `path` is "-" and standard output is a terminal: binary data
//! (`what`, e.g. ".npy") is not for a terminal.
void refuse_binary_to_terminal(const std::string& flag, const std::string& path, const std::string& what);

//! Throws usage_error when the output `path` is the same file (device and inode) as `input`.
void refuse_overwriting_input(const std::string& flag, const std::string& path, const std::string& input);

//! An output path typed after `flag`: an empty name is a command-line error (usage_error
//! "FLAG: empty file name"), never standard output or "not given".
std::string output_path(const std::string& flag, const std::string& text);

//! A file a run names on its command line: the flag that gave it and its path ("-" = standard
//! stream, "" = not given).
using NamedPath = std::pair<std::string, std::string>;

//! Every rule on a run's files at once, before anything is written: no two outputs on standard
//! output or on one file (the same path, or the same device and inode), and no output over one
//! of the inputs. Throws usage_error (exit 2) naming both flags.
void check_outputs(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs);

}  // namespace throwkit::cli
