// The words of one line of a small text format (scene files, collision files): split at white
// space, everything from '#' on a comment.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace throwkit {

inline std::vector<std::string> line_words(std::string line) {
  const size_t hash = line.find('#');
  if (hash != std::string::npos) line.resize(hash);
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace throwkit
