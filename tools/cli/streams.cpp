#include "cli/streams.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "throwkit/core/error.hpp"

namespace throwkit::cli {

void require_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  for (size_t i = 0; i < outputs.size(); ++i)
    for (size_t j = i + 1; j < outputs.size(); ++j)
      if (outputs[i].second == "-" && outputs[j].second == "-")
        throw usage_error(outputs[i].first + " and " + outputs[j].first +
                          " both write to standard output: send one of them to a file");
}

void refuse_binary_to_terminal(const std::string& flag, const std::string& path, const std::string& what) {
  if (path == "-" && ::isatty(STDOUT_FILENO))
    throw usage_error(flag + ": refusing to write " + what + " (binary) to a terminal: give a file or redirect");
}

void refuse_overwriting_input(const std::string& flag, const std::string& path, const std::string& input) {
  if (path.empty() || path == "-" || input.empty() || input == "-") return;
  struct stat a, b;
  if (::stat(path.c_str(), &a) != 0 || ::stat(input.c_str(), &b) != 0) return;
  if (a.st_dev == b.st_dev && a.st_ino == b.st_ino)
    throw usage_error(flag + ": '" + path + "' is the input file '" + input + "': refusing to overwrite an input");
}

namespace {
// Same file: same device and inode when both exist, else the same absolute path with symlinks
// resolved as far as they exist (two outputs not created yet).
bool same_file(const std::string& a, const std::string& b) {
  struct stat sa, sb;
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code ea, eb;
  const auto ca = std::filesystem::weakly_canonical(std::filesystem::absolute(a), ea),
             cb = std::filesystem::weakly_canonical(std::filesystem::absolute(b), eb);
  return !ea && !eb && ca == cb;
}
bool is_file(const std::string& p) { return !p.empty() && p != "-"; }
}  // namespace

std::string output_path(const std::string& flag, const std::string& text) {
  if (text.empty()) throw usage_error(flag + ": empty file name");
  return text;
}

void check_outputs(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& inputs) {
  require_distinct_outputs(outputs);
  for (size_t i = 0; i < outputs.size(); ++i) {
    const auto& [flag, path] = outputs[i];
    if (!is_file(path)) continue;
    for (size_t j = i + 1; j < outputs.size(); ++j)
      if (is_file(outputs[j].second) && same_file(path, outputs[j].second))
        throw usage_error(flag + " and " + outputs[j].first + " both write to '" + path +
                          "': give each output its own file");
    for (const auto& [in_flag, in_path] : inputs)
      if (is_file(in_path) && same_file(path, in_path))
        throw usage_error(flag + ": '" + path + "' is the " + in_flag + " input '" + in_path +
                          "': refusing to overwrite an input");
  }
}

}  // namespace throwkit::cli
