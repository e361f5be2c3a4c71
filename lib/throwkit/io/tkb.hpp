// The .tkb v1 flat binary file format (docs/FORMAT.md): header with magic, version and kind,
// key=value metadata, an array directory, 64-byte aligned little-endian C-order payloads,
// and a checksum + end-marker trailer. Writes are atomic (temp file, fsync, rename).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace throwkit::tkb {

//! Format version written by this library; readers refuse a newer major.
constexpr uint16_t kMajor = 1;
constexpr uint16_t kMinor = 0;

//! File kinds (stored as text in the header).
inline constexpr const char* kKindBrt = "BRT";
inline constexpr const char* kKindHedgehog = "HEDGEHOG";
inline constexpr const char* kKindFlipset = "FLIPSET";

//! Element types of stored arrays.
enum class DType : uint8_t { f64 = 1, f32 = 2, i32 = 3, i64 = 4, u8 = 5 };
size_t dtype_size(DType t);
const char* dtype_name(DType t);  //!< "f64", "f32", "i32", "i64", "u8"

template <class T> constexpr DType dtype_of();
template <> constexpr DType dtype_of<double>() { return DType::f64; }
template <> constexpr DType dtype_of<float>() { return DType::f32; }
template <> constexpr DType dtype_of<int32_t>() { return DType::i32; }
template <> constexpr DType dtype_of<int64_t>() { return DType::i64; }
template <> constexpr DType dtype_of<uint8_t>() { return DType::u8; }

//! One array's directory entry.
struct ArrayInfo {
  std::string name;
  DType dtype = DType::f64;
  std::vector<int64_t> shape;         //!< C order, last index fastest; empty = scalar
  std::vector<std::string> columns;   //!< optional names of the last axis (2-D tables)
  uint64_t offset = 0;                //!< payload offset from the start of the file [bytes]
  uint64_t nbytes = 0;                //!< payload size [bytes]
  int64_t elements() const;           //!< product of shape (1 for a scalar)
};

//! Builds a file in memory, then writes it atomically.
class Writer {
 public:
  //! `kind`: 1-32 characters of [A-Z0-9_] (else internal_error).
  explicit Writer(std::string kind);

  //! Adds or replaces a metadata entry. Keys: [A-Za-z0-9_.-]+ (else internal_error); values are
  //! one line: any '\n' or '\r' in a value is stored as a space.
  void set_meta(const std::string& key, const std::string& value);
  void set_meta(const std::string& key, double value);  //!< format_double (shortest exact)
  void set_meta(const std::string& key, long value);
  //! Any other integer type (int, size_t, ...), so set_meta("n", 3) is not ambiguous.
  template <class I, std::enable_if_t<std::is_integral_v<I> && !std::is_same_v<I, bool> &&
                                          !std::is_same_v<I, long>, int> = 0>
  void set_meta(const std::string& key, I value) {
    set_meta(key, std::to_string(value));
  }

  //! Copies product(shape) elements of `data` as array `name` ([A-Za-z0-9_.-]+, unique) with the
  //! given shape (dims >= 0; {} = scalar). `columns`, when given, names the last axis (one name per
  //! entry, no ',' or line breaks). Violations are bugs in the caller: internal_error.
  template <class T>
  void add_array(const std::string& name, const T* data, std::vector<int64_t> shape,
                 std::vector<std::string> columns = {}) {
    add_raw(name, dtype_of<T>(), reinterpret_cast<const uint8_t*>(data), std::move(shape),
            std::move(columns));
  }
  //! Convenience for a row-major 2-D Eigen matrix (rows x cols).
  template <class Derived>
  void add_matrix(const std::string& name, const Eigen::DenseBase<Derived>& m,
                  std::vector<std::string> columns = {}) {
    using T = typename Derived::Scalar;
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = m;
    add_array<T>(name, rm.data(), {static_cast<int64_t>(rm.rows()), static_cast<int64_t>(rm.cols())},
                 std::move(columns));
  }

  //! Serialises to bytes (what write() puts on disk).
  std::vector<uint8_t> bytes() const;
  //! Writes a temp file in PATH's folder (write_file_atomic), fsyncs, renames to PATH. "-" writes to stdout.
  //! Throws internal_error on I/O failure; never leaves a partial file under PATH.
  void write(const std::string& path) const;

 private:
  void add_raw(const std::string& name, DType dtype, const uint8_t* data, std::vector<int64_t> shape,
               std::vector<std::string> columns);
  struct Entry {
    ArrayInfo info;
    std::vector<uint8_t> payload;
  };
  std::string kind_;
  std::vector<std::pair<std::string, std::string>> meta_;
  std::vector<Entry> arrays_;
};

//! A read-only, validated, memory-mapped .tkb file. Arrays are views into the mapping.
class File {
 public:
  //! Opens and fully validates PATH ("-" reads stdin into memory). When `expected_kind` is
  //! non-empty, a different kind is refused: "PATH: is a HEDGEHOG file, need a BRT file".
  //! Every failure throws file_error(PATH, what): not a throwkit file, unsupported version,
  //! truncated, checksum mismatch, malformed directory, ...
  static File open(const std::string& path, const std::string& expected_kind = "");
  //! Validates an in-memory image (used by open, tests and the fuzzer).
  static File from_bytes(std::vector<uint8_t> bytes, const std::string& name,
                         const std::string& expected_kind = "");

  File(File&&) noexcept;
  File& operator=(File&&) noexcept;
  ~File();

  const std::string& path() const;
  const std::string& kind() const;
  uint64_t size() const;      //!< file length [bytes]
  uint32_t checksum() const;  //!< stored (and verified) CRC-32C of everything before the trailer
  uint16_t major() const;
  uint16_t minor() const;
  const std::vector<std::pair<std::string, std::string>>& metadata() const;
  std::optional<std::string> meta(const std::string& key) const;
  //! Required metadata; missing -> file_error "missing metadata key 'KEY'".
  std::string meta_required(const std::string& key) const;
  double meta_double(const std::string& key) const;  //!< required, parsed strictly
  const std::vector<ArrayInfo>& arrays() const;
  const ArrayInfo* find(const std::string& name) const;  //!< nullptr when absent
  //! Required array; missing -> "missing array 'NAME'"; wrong dtype or rank (when rank >= 0)
  //! -> "array 'NAME' is f32, need f64" / "... has rank 1, need 2".
  const ArrayInfo& require(const std::string& name, DType dtype, int rank = -1) const;
  const uint8_t* payload(const ArrayInfo& a) const;  //!< 64-byte aligned in the mapping

  //! Typed flat view of a required array.
  template <class T>
  Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, 1>> vector(const std::string& name) const {
    const ArrayInfo& a = require(name, dtype_of<T>());
    return {reinterpret_cast<const T*>(payload(a)), static_cast<Eigen::Index>(a.elements())};
  }
  //! Row-major view of a required 2-D array.
  template <class T>
  Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> matrix(
      const std::string& name) const {
    const ArrayInfo& a = require(name, dtype_of<T>(), 2);
    return {reinterpret_cast<const T*>(payload(a)), static_cast<Eigen::Index>(a.shape[0]),
            static_cast<Eigen::Index>(a.shape[1])};
  }

 private:
  File();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace throwkit::tkb
