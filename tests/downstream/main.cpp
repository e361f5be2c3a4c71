// A downstream program: writes a small .tkb file with the installed libthrowkit, reads it back
// and prints what it read.   Usage: downstream OUT.tkb
#include <cstdio>
#include <exception>
#include <vector>

#include "throwkit/core/format.hpp"
#include "throwkit/core/version.hpp"
#include "throwkit/io/tkb.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: downstream OUT.tkb\n");
    return 2;
  }
  try {
    namespace tkb = throwkit::tkb;
    tkb::Writer w("DOWNSTREAM");
    w.set_meta("speed", 0.2);
    const std::vector<double> v = {0.1, 0.2, 0.3};
    w.add_array<double>("v", v.data(), {3});
    w.write(argv[1]);
    const tkb::File f = tkb::File::open(argv[1]);
    std::printf("%s kind=%s speed=%s v[2]=%s\n", throwkit::version(), f.kind().c_str(),
                f.meta_required("speed").c_str(), throwkit::format_double(f.vector<double>("v")[2]).c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "downstream: %s\n", e.what());
    return 1;
  }
}
