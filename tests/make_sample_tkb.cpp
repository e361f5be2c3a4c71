// Test helper: writes a .tkb file holding every dtype and rank with values given by simple
// formulas, so CLI tests can re-derive each value independently (see tests/cli_tk_tools.sh).
//   make_sample_tkb OUT [--kind KIND] [--rows N]
// Arrays (k = flat C-order index):
//   table  f64 [N, 3] columns a,b,c   (k + 1) / 7, negated for odd k
//   vec    f32 [N]                    float((k + 1) / 3)
//   idx    i32 [N, 2]                 7 k - 100
//   wide   i64 [3]                    INT64_MIN, 0, INT64_MAX
//   cube   u8  [2, 3, 4]              (11 k) mod 256
//   scalar f64 []                     9.81
//   empty  f64 [0, 3] columns x,y,z
// Or a copy of a file with values changed, written with a valid checksum (for tests of what the
// readers check beyond the checksum):
//   make_sample_tkb OUT --from IN [--set ARRAY,ROW,COLUMN,VALUE]... [--meta KEY=VALUE]...
// COLUMN is a column name of a 2-D f64 array, VALUE any number strtod reads (nan, inf, 1e300).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "throwkit/core/error.hpp"
#include "throwkit/io/tkb.hpp"

namespace {

namespace tkb = throwkit::tkb;

struct SetValue {
  std::string array, column;
  long row = 0;
  double value = 0;
};

template <class T>
void copy_array(tkb::Writer& w, const tkb::File& f, const tkb::ArrayInfo& a) {
  std::vector<T> v(static_cast<std::size_t>(a.elements()));
  if (!v.empty()) std::memcpy(v.data(), f.payload(a), v.size() * sizeof(T));
  w.add_array(a.name, v.data(), a.shape, a.columns);
}

int copy_with_changes(const std::string& in, const std::string& out, const std::vector<SetValue>& sets,
                      const std::vector<std::pair<std::string, std::string>>& metas) {
  const tkb::File f = tkb::File::open(in);
  tkb::Writer w(f.kind());
  for (const auto& [k, v] : f.metadata()) w.set_meta(k, v);
  for (const auto& [k, v] : metas) w.set_meta(k, v);
  for (const tkb::ArrayInfo& a : f.arrays()) {
    std::vector<SetValue> mine;
    for (const SetValue& s : sets)
      if (s.array == a.name) mine.push_back(s);
    if (mine.empty()) {
      switch (a.dtype) {
        case tkb::DType::f64: copy_array<double>(w, f, a); break;
        case tkb::DType::f32: copy_array<float>(w, f, a); break;
        case tkb::DType::i32: copy_array<int32_t>(w, f, a); break;
        case tkb::DType::i64: copy_array<int64_t>(w, f, a); break;
        case tkb::DType::u8: copy_array<uint8_t>(w, f, a); break;
      }
      continue;
    }
    if (a.dtype != tkb::DType::f64 || a.shape.size() != 2) {
      std::fprintf(stderr, "make_sample_tkb: --set: array '%s' is not a 2-D f64 table\n", a.name.c_str());
      return 2;
    }
    std::vector<double> v(static_cast<std::size_t>(a.elements()));
    if (!v.empty()) std::memcpy(v.data(), f.payload(a), v.size() * sizeof(double));
    for (const SetValue& s : mine) {
      long col = -1;
      for (std::size_t c = 0; c < a.columns.size(); ++c)
        if (a.columns[c] == s.column) col = static_cast<long>(c);
      if (col < 0 || s.row < 0 || s.row >= a.shape[0]) {
        std::fprintf(stderr, "make_sample_tkb: --set: no row %ld, column '%s' in '%s'\n", s.row, s.column.c_str(),
                     a.name.c_str());
        return 2;
      }
      v[static_cast<std::size_t>(s.row * a.shape[1] + col)] = s.value;
    }
    w.add_array(a.name, v.data(), a.shape, a.columns);
  }
  w.write(out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out, kind = tkb::kKindBrt, from;
  std::vector<SetValue> sets;
  std::vector<std::pair<std::string, std::string>> metas;
  long rows = 5;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--from" && i + 1 < argc) {
      from = argv[++i];
    } else if (a == "--set" && i + 1 < argc) {
      const std::string v = argv[++i];
      const std::size_t c1 = v.find(','), c2 = v.find(',', c1 + 1), c3 = v.find(',', c2 + 1);
      if (c1 == std::string::npos || c2 == std::string::npos || c3 == std::string::npos) {
        std::fprintf(stderr, "make_sample_tkb: --set ARRAY,ROW,COLUMN,VALUE\n");
        return 2;
      }
      sets.push_back({v.substr(0, c1), v.substr(c2 + 1, c3 - c2 - 1), std::strtol(v.c_str() + c1 + 1, nullptr, 10),
                      std::strtod(v.c_str() + c3 + 1, nullptr)});
    } else if (a == "--meta" && i + 1 < argc) {
      const std::string v = argv[++i];
      const std::size_t eq = v.find('=');
      if (eq == std::string::npos) {
        std::fprintf(stderr, "make_sample_tkb: --meta KEY=VALUE\n");
        return 2;
      }
      metas.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (a == "--kind" && i + 1 < argc) {
      kind = argv[++i];
    } else if (a == "--rows" && i + 1 < argc) {
      rows = std::strtol(argv[++i], nullptr, 10);
    } else if (out.empty() && (a == "-" || a[0] != '-')) {
      out = a;
    } else {
      std::fprintf(stderr, "usage: make_sample_tkb OUT [--kind KIND] [--rows N]\n");
      return 2;
    }
  }
  if (out.empty() || rows < 0) {
    std::fprintf(stderr, "usage: make_sample_tkb OUT [--kind KIND] [--rows N]\n");
    return 2;
  }
  try {
    if (!from.empty()) return copy_with_changes(from, out, sets, metas);
    tkb::Writer w(kind);
    w.set_meta("tool", "make_sample_tkb");
    w.set_meta("rows", rows);
    w.set_meta("gravity", 9.81);
    w.set_meta("x-future-key", "tolerated by readers");

    const size_t n = static_cast<size_t>(rows);
    std::vector<double> table(3 * n);
    for (size_t k = 0; k < table.size(); ++k) table[k] = (k % 2 ? -1.0 : 1.0) * ((k + 1) / 7.0);
    w.add_array("table", table.data(), {rows, 3}, {"a", "b", "c"});
    std::vector<float> vec(n);
    for (size_t k = 0; k < n; ++k) vec[k] = static_cast<float>((k + 1) / 3.0);
    w.add_array("vec", vec.data(), {rows});
    std::vector<int32_t> idx(2 * n);
    for (size_t k = 0; k < idx.size(); ++k) idx[k] = static_cast<int32_t>(7 * static_cast<long>(k) - 100);
    w.add_array("idx", idx.data(), {rows, 2});
    const int64_t wide[3] = {std::numeric_limits<int64_t>::min(), 0, std::numeric_limits<int64_t>::max()};
    w.add_array("wide", wide, {3});
    uint8_t cube[24];
    for (int k = 0; k < 24; ++k) cube[k] = static_cast<uint8_t>((11 * k) % 256);
    w.add_array("cube", cube, {2, 3, 4});
    const double g = 9.81;
    w.add_array("scalar", &g, {});
    w.add_array<double>("empty", nullptr, {0, 3}, {"x", "y", "z"});
    w.write(out);
  } catch (const throwkit::Error& e) {
    std::fprintf(stderr, "make_sample_tkb: %s\n", e.what());
    return static_cast<int>(e.code());
  }
  return 0;
}
