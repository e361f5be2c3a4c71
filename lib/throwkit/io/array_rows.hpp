// One array of a .tkb file as rows of named columns (tk-dump): `wide`, the array as it is (rows
// of its last axis), or `long`, one row per cell of a gridded array with its key columns first
// (a hedgehog's vmax: d,z,phi,gamma,vmax), so the rows can be plotted or joined as they are.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "throwkit/io/npy.hpp"
#include "throwkit/io/row_writer.hpp"
#include "throwkit/io/schema.hpp"
#include "throwkit/io/tkb.hpp"

namespace throwkit::tkb {

//! How an array becomes rows.
enum class ArrayLayout { long_rows, wide };
const char* array_layout_name(ArrayLayout l);  //!< "long" / "wide"

//! One resolved key column: the values of its 1-D axis array, or a 0-based counter.
struct KeyColumn {
  std::string name;
  int64_t count = 0;
  const double* values = nullptr;  //!< nullptr = counter 0..count-1
};

//! The rows an array is written as.
struct ArrayRows {
  const ArrayInfo* array = nullptr;
  std::vector<KeyColumn> keys;      //!< leading axes, in order (empty when not keyed)
  std::vector<std::string> values;  //!< value columns of each row
  int64_t rows = 0;
  std::vector<std::string> columns() const;  //!< keys then values
};

//! The rows of array `a` of `f`. Wide: the header is the stored column names, else the array's
//! name (1-D, scalar: one value a row; a 1-D array with column names is one row) or c0,c1,... of
//! the last axis (higher ranks flattened). Long: the same unless `axes` (the array's schema
//! AxisSpecs) key its leading axes; then one row per key cell, value columns the stored names, the
//! array's name (no axis left) or c0,... A key array of the wrong dtype or length: file_error (3).
ArrayRows array_rows(const File& f, const ArrayInfo& a, ArrayLayout layout, const std::vector<AxisSpec>& axes);

//! Writes every row: keys as numbers (counters as integers), values in the array's dtype.
void write_rows(const File& f, const ArrayRows& r, RowWriter& out);

//! The rows packed as records for a structured .npy (keys f64 or i64 counters, values in the
//! array's dtype): the fields and the bytes.
struct Records {
  std::vector<npy::Field> fields;
  std::vector<uint8_t> bytes;
};
Records pack_records(const File& f, const ArrayRows& r);

}  // namespace throwkit::tkb
