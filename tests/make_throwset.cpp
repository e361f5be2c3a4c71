// Test helper: writes a THROWSET .tkb (the kind hedgehog-query writes) from lines on stdin, each
// "q1..q7 dq1..dq7 target_x target_y target_z" (17 numbers). The columns are stored in another
// order with an extra column, so readers must find them by name. With KEY=VALUE arguments,
// those metadata too (e.g. robot_sha256=... to stand for another robot's file).
//   make_throwset OUT [KEY=VALUE ...] < rows.txt
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "throwkit/core/error.hpp"
#include "throwkit/io/tkb.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: make_throwset OUT [KEY=VALUE ...] < rows.txt\n");
    return 2;
  }
  std::vector<std::string> cols = {"target_x", "target_y", "target_z", "speed"};
  for (int i = 1; i <= 7; ++i) cols.push_back("dq" + std::to_string(i));
  for (int i = 1; i <= 7; ++i) cols.push_back("q" + std::to_string(i));
  std::vector<double> data;
  long rows = 0;
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    double v[17];
    int n = 0;
    while (n < 17 && in >> v[n]) ++n;
    if (n == 0) continue;
    if (n != 17) {
      std::fprintf(stderr, "make_throwset: line %ld: need 17 numbers\n", rows + 1);
      return 2;
    }
    data.insert(data.end(), {v[14], v[15], v[16], -1.0});
    data.insert(data.end(), v + 7, v + 14);
    data.insert(data.end(), v, v + 7);
    ++rows;
  }
  try {
    throwkit::tkb::Writer w("THROWSET");
    w.set_meta("tool", "make_throwset");
    for (int k = 2; k < argc; ++k) {
      const std::string kv = argv[k];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) {
        std::fprintf(stderr, "make_throwset: '%s' is not KEY=VALUE\n", argv[k]);
        return 2;
      }
      w.set_meta(kv.substr(0, eq), kv.substr(eq + 1));
    }
    w.add_array("throws", data.data(), {rows, static_cast<int64_t>(cols.size())}, cols);
    w.write(argv[1]);
  } catch (const throwkit::Error& e) {
    std::fprintf(stderr, "make_throwset: %s\n", e.what());
    return 4;
  }
  return 0;
}
