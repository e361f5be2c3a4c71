// NumPy .npy (format version 1.0) export of one array, so results load with numpy.load().
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "throwkit/io/tkb.hpp"

namespace throwkit::npy {

//! NumPy type string of a dtype: "<f8", "<f4", "<i4", "<i8", "|u1".
const char* descr(tkb::DType dtype);

//! The .npy v1.0 header (magic, version, length, dict padded so the data starts at a multiple
//! of 64 bytes) for a C-order little-endian array of `shape` ({} = scalar).
std::vector<uint8_t> header(tkb::DType dtype, const std::vector<int64_t>& shape);

//! One field of a structured (record) array: its name and dtype.
struct Field {
  std::string name;
  tkb::DType dtype;
};
//! The header of a 1-D structured array of `rows` records with these fields (packed, in order):
//! descr `[('d', '<f8'), ('vmax', '<f8')]`, so numpy.load() gives named columns.
std::vector<uint8_t> record_header(const std::vector<Field>& fields, int64_t rows);

//! Writes header + the product(shape) * dtype_size bytes at `data` to PATH, atomically
//! (throwkit/atomic_file.hpp; "-" = stdout). I/O failure: internal_error (exit 4).
void write(const std::string& path, tkb::DType dtype, const std::vector<int64_t>& shape,
           const uint8_t* data);
//! Writes record_header + `bytes` (rows * sum of field sizes, packed little-endian records).
void write_records(const std::string& path, const std::vector<Field>& fields, int64_t rows,
                   const std::vector<uint8_t>& bytes);

}  // namespace throwkit::npy
