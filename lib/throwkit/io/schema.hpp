// One schema per .tkb kind (docs/FORMAT.md, "File kinds"): the table of a kind's arrays and
// metadata keys. The writer of a kind refuses anything the table does not declare, its reader
// validates files against it, and FORMAT.md's per-kind tables are generated from it
// (tests/gen_format_tables.cpp), so the three cannot drift.
#pragma once

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "throwkit/io/tkb.hpp"

namespace throwkit::tkb {

//! Whether a file must have the array or key.
enum class Presence { required, optional };

//! Text form of a metadata value, checked on write and on read.
enum class MetaType {
  text,      //!< any one-line text
  integer,   //!< decimal integer, e.g. `-3`
  real,      //!< number as format_double writes it; `inf`/`-inf` allowed, `nan` not
  boolean,   //!< `true` or `false` (the one spelling of every kind)
  range,     //!< grid `START:STEP:STOP` of numbers, inclusive
  interval,  //!< `MIN:MAX` of numbers
  list,      //!< comma-separated numbers, e.g. `0,0.5,1`
  sha256,    //!< 64 lowercase hexadecimal digits
  choice,    //!< one word of KeySpec::choices
};
const char* meta_type_name(MetaType t);         //!< "text", "int", "float", "bool", ...
const char* meta_type_description(MetaType t);  //!< one line for FORMAT.md
//! Every MetaType, in declaration order (for documentation).
const std::vector<MetaType>& meta_types();

//! One name of an array's last axis.
struct ColumnSpec {
  std::string name;
  std::string unit;         //!< e.g. "m/s"; empty when dimensionless
  std::string description;
};

//! One key axis of a gridded array (tk-dump --long): the leading axes of the array are keyed, in
//! order, by 1-D arrays of the same file (an axis whose array the file lacks is skipped, e.g. the
//! optional `d` of a mobile hedgehog), or by a 0-based counter (`index`), which keys an axis only
//! when the array has one left for it (the hedgehog's `K` axis when `keep > 1`).
struct AxisSpec {
  std::string name;
  bool index = false;
};

//! One array of a kind.
struct ArraySpec {
  std::string name;
  DType dtype = DType::f64;
  int rank = -1;                    //!< number of axes; -1 = depends on the file (see shape)
  std::string shape;                //!< documented shape, e.g. "[N, 7]"
  std::vector<ColumnSpec> columns;  //!< fixed names of the last axis, checked by the reader
  std::string column_rule;          //!< when the names vary per file: how they are formed
  std::string unit;                 //!< unit of every element, when there is one
  std::string description;
  Presence presence = Presence::required;
  std::vector<AxisSpec> axes;       //!< key axes of a gridded array; empty = not gridded

  ArraySpec(std::string name_, DType dtype_, int rank_, std::string shape_, std::vector<ColumnSpec> columns_,
            std::string column_rule_, std::string unit_, std::string description_,
            Presence presence_ = Presence::required, std::vector<AxisSpec> axes_ = {})
      : name(std::move(name_)), dtype(dtype_), rank(rank_), shape(std::move(shape_)), columns(std::move(columns_)),
        column_rule(std::move(column_rule_)), unit(std::move(unit_)), description(std::move(description_)),
        presence(presence_), axes(std::move(axes_)) {}
};

//! One metadata key of a kind.
struct KeySpec {
  std::string name;
  MetaType type = MetaType::text;
  std::string unit;                  //!< unit of the value (of each number of a range/list)
  std::string description;
  Presence presence = Presence::required;
  std::vector<std::string> choices;  //!< the allowed words of a `choice`
  std::string sentinel;              //!< a word allowed instead of a value (e.g. `none`)
  bool varies = false;               //!< may differ between the files of one run (shards)

  KeySpec(std::string name_, MetaType type_, std::string unit_ = "", std::string description_ = "",
          Presence presence_ = Presence::required, std::vector<std::string> choices_ = {},
          std::string sentinel_ = "", bool varies_ = false)
      : name(std::move(name_)), type(type_), unit(std::move(unit_)), description(std::move(description_)),
        presence(presence_), choices(std::move(choices_)), sentinel(std::move(sentinel_)), varies(varies_) {}
};

//! A kind's table: the single source of its arrays and keys.
struct Schema {
  std::string kind;  //!< e.g. "BRT"
  std::vector<ArraySpec> arrays;
  std::vector<KeySpec> keys;
  const ArraySpec* array(const std::string& name) const;  //!< nullptr when not declared
  const KeySpec* key(const std::string& name) const;      //!< nullptr when not declared
};

//! The one boolean spelling of metadata: "true" / "false".
inline const char* format_bool(bool v) { return v ? "true" : "false"; }

//! Empty when `value` is a valid value of `key`, else what is wrong, e.g. "is 'x', need an integer".
std::string check_value(const KeySpec& key, const std::string& value);

//! Validates an opened file against the schema: its kind, every required key and array, the
//! value of every declared key, dtype/rank/column names of every declared array present. The
//! first problem throws file_error(PATH, what) (exit 3), e.g. "missing metadata key 'dt'",
//! "metadata 'dt' is 'abc', need a number", "array 'states' has columns a,b, need dist,dz".
//! Keys and arrays the schema does not know are tolerated (newer writers may add some).
void validate(const File& file, const Schema& schema);
//! File::open(PATH, schema.kind) followed by validate().
File open(const std::string& path, const Schema& schema);

//! A Writer bound to a kind's schema. Setting a key or adding an array the schema does not
//! declare, with a value of the wrong form, or of the wrong dtype/rank/columns, is a bug in the
//! writer: internal_error at once. bytes()/write() also refuse a missing required key or array.
class SchemaWriter {
 public:
  explicit SchemaWriter(const Schema& schema);

  void set_meta(const std::string& key, const std::string& value);
  void set_meta(const std::string& key, const char* value) { set_meta(key, std::string(value)); }
  void set_meta(const std::string& key, double value);  //!< format_double
  void set_meta(const std::string& key, long value);
  void set_meta(const std::string& key, bool value) { set_meta(key, std::string(format_bool(value))); }
  template <class I, std::enable_if_t<std::is_integral_v<I> && !std::is_same_v<I, bool> &&
                                          !std::is_same_v<I, long>, int> = 0>
  void set_meta(const std::string& key, I value) {
    set_meta(key, std::to_string(value));
  }

  //! As Writer::add_array, for a declared array.
  template <class T>
  void add_array(const std::string& name, const T* data, std::vector<int64_t> shape,
                 std::vector<std::string> columns = {}) {
    check_array(name, dtype_of<T>(), shape, columns);
    writer_.add_array(name, data, std::move(shape), std::move(columns));
  }

  std::vector<uint8_t> bytes() const;       //!< Writer::bytes after the completeness check
  void write(const std::string& path) const;  //!< Writer::write after the completeness check
  const Schema& schema() const { return *schema_; }

 private:
  void check_array(const std::string& name, DType dtype, const std::vector<int64_t>& shape,
                   const std::vector<std::string>& columns);  // also records the name
  void check_complete() const;
  const Schema* schema_;
  Writer writer_;
  std::vector<std::string> keys_, arrays_;  // set so far
};

}  // namespace throwkit::tkb
