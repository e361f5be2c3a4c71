#include "throwkit/io/array_rows.hpp"

#include <cstring>

#include "throwkit/core/error.hpp"

namespace throwkit::tkb {

namespace {

std::vector<std::string> counter_names(int64_t n) {
  std::vector<std::string> names;
  for (int64_t j = 0; j < n; ++j) names.push_back("c" + std::to_string(j));
  return names;
}

int64_t product(const std::vector<int64_t>& shape, size_t from, size_t to) {
  int64_t n = 1;
  for (size_t i = from; i < to; ++i) n *= shape[i];
  return n;
}

// The array as it is: rows of its last axis.
ArrayRows wide_rows(const ArrayInfo& a) {
  ArrayRows r;
  r.array = &a;
  int64_t row_len = 1;
  if (!a.columns.empty()) {
    r.values = a.columns;
    row_len = static_cast<int64_t>(a.columns.size());
  } else if (a.shape.size() <= 1) {
    r.values = {a.name};
  } else {
    row_len = a.shape.back();
    r.values = counter_names(row_len);
  }
  r.rows = row_len > 0 ? a.elements() / row_len : 0;
  return r;
}

template <class T>
T load(const uint8_t* p, int64_t i) {
  T v;
  std::memcpy(&v, p + sizeof(T) * static_cast<size_t>(i), sizeof(T));
  return v;
}

Cell value_cell(DType t, const uint8_t* p, int64_t i) {
  switch (t) {
    case DType::f64: return Cell(load<double>(p, i));
    case DType::f32: return Cell(static_cast<double>(load<float>(p, i)));
    case DType::i32: return Cell::of_integer(load<int32_t>(p, i));
    case DType::i64: return Cell::of_integer(load<int64_t>(p, i));
    case DType::u8: return Cell::of_integer(p[i]);
  }
  throw internal_error("array_rows: unknown dtype");
}

// Calls fn(k, key index) for every key column of row `row` (C order: the last key fastest).
template <class Fn>
void for_each_key(const ArrayRows& r, int64_t row, Fn fn) {
  std::vector<int64_t> idx(r.keys.size());
  for (size_t k = r.keys.size(); k-- > 0;) {
    idx[k] = row % r.keys[k].count;
    row /= r.keys[k].count;
  }
  for (size_t k = 0; k < r.keys.size(); ++k) fn(k, idx[k]);
}

}  // namespace

const char* array_layout_name(ArrayLayout l) { return l == ArrayLayout::wide ? "wide" : "long"; }

std::vector<std::string> ArrayRows::columns() const {
  std::vector<std::string> c;
  for (const KeyColumn& k : keys) c.push_back(k.name);
  c.insert(c.end(), values.begin(), values.end());
  return c;
}

ArrayRows array_rows(const File& f, const ArrayInfo& a, ArrayLayout layout, const std::vector<AxisSpec>& axes) {
  if (layout == ArrayLayout::wide || axes.empty()) return wide_rows(a);
  const size_t leading = a.shape.size() - (a.columns.empty() || a.shape.empty() ? 0 : 1);
  ArrayRows r;
  r.array = &a;
  for (const AxisSpec& ax : axes) {
    const size_t i = r.keys.size();
    if (ax.index) {
      if (i < leading) r.keys.push_back({ax.name, a.shape[i], nullptr});
      continue;
    }
    const ArrayInfo* k = f.find(ax.name);
    if (!k) continue;
    if (k->dtype != DType::f64 || k->shape.size() != 1)
      throw file_error(f.path(), "key axis '" + ax.name + "' of array '" + a.name + "' is not a 1-D f64 array");
    if (i >= leading || k->shape[0] != a.shape[i])
      throw file_error(f.path(), "key axis '" + ax.name + "' has " + std::to_string(k->shape[0]) +
                                     " values, array '" + a.name + "' has " +
                                     (i < leading ? std::to_string(a.shape[i]) : std::string("no axis")) + " for it");
    r.keys.push_back({ax.name, k->shape[0], reinterpret_cast<const double*>(f.payload(*k))});
  }
  if (r.keys.empty()) return wide_rows(a);
  const size_t nk = r.keys.size();
  const int64_t per_row = product(a.shape, nk, a.shape.size());
  if (nk == a.shape.size())
    r.values = {a.name};
  else if (nk + 1 == a.shape.size() && !a.columns.empty())
    r.values = a.columns;
  else
    r.values = counter_names(per_row);
  r.rows = product(a.shape, 0, nk);
  return r;
}

void write_rows(const File& f, const ArrayRows& r, RowWriter& out) {
  const ArrayInfo& a = *r.array;
  const uint8_t* p = f.payload(a);
  const int64_t per_row = static_cast<int64_t>(r.values.size());
  std::vector<Cell> cells(r.keys.size() + r.values.size());
  for (int64_t row = 0; row < r.rows; ++row) {
    for_each_key(r, row, [&](size_t k, int64_t i) {
      const KeyColumn& key = r.keys[k];
      cells[k] = key.values ? Cell(key.values[i]) : Cell::of_integer(i);
    });
    for (int64_t j = 0; j < per_row; ++j) cells[r.keys.size() + j] = value_cell(a.dtype, p, row * per_row + j);
    out.row(cells);
  }
}

Records pack_records(const File& f, const ArrayRows& r) {
  const ArrayInfo& a = *r.array;
  Records rec;
  for (const KeyColumn& k : r.keys) rec.fields.push_back({k.name, k.values ? DType::f64 : DType::i64});
  for (const std::string& v : r.values) rec.fields.push_back({v, a.dtype});
  const size_t vsize = dtype_size(a.dtype), per_row = r.values.size();
  const size_t row_bytes = 8 * r.keys.size() + vsize * per_row;
  rec.bytes.resize(row_bytes * static_cast<size_t>(r.rows));
  const uint8_t* p = f.payload(a);
  for (int64_t row = 0; row < r.rows; ++row) {
    uint8_t* out = rec.bytes.data() + row_bytes * static_cast<size_t>(row);
    for_each_key(r, row, [&](size_t k, int64_t i) {
      const KeyColumn& key = r.keys[k];
      if (key.values)
        std::memcpy(out + 8 * k, &key.values[i], 8);
      else
        std::memcpy(out + 8 * k, &i, 8);
    });
    std::memcpy(out + 8 * r.keys.size(), p + vsize * per_row * static_cast<size_t>(row), vsize * per_row);
  }
  return rec;
}

}  // namespace throwkit::tkb
