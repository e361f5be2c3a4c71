// Rows of named columns as text, for every tool that prints rows: a CSV header line and one
// comma-separated line per row, or JSON Lines (one object per row, keys in column order).
// Numbers are format_double (shortest exact text: they read back bit for bit); JSON writes inf and nan as null.
#pragma once

#include <string>
#include <vector>

#include "throwkit/io/atomic_file.hpp"

namespace throwkit {

//! Text layout of rows.
enum class RowFormat { csv, jsonl };
//! "csv" / "jsonl".
const char* row_format_name(RowFormat f);

//! One value of a row: a number, an integer, a text, or nothing (CSV: empty, JSON: null).
struct Cell {
  enum class Kind { number, integer, text, none } kind = Kind::none;
  double number = 0;
  long long integer = 0;
  std::string text;

  Cell() = default;
  Cell(double v) : kind(Kind::number), number(v) {}                 // NOLINT: implicit by design
  static Cell of_integer(long long v);
  static Cell of_text(std::string v);
  //! A free text (a reason) made safe to split rows on commas: commas become ';', quotes and line
  //! breaks spaces.
  static Cell of_reason(std::string v);
};

//! The text of Cell::of_reason.
std::string comma_free(std::string s);

//! Writes rows through a TextOut; the CSV header is written by the constructor.
class RowWriter {
 public:
  RowWriter(TextOut& out, std::vector<std::string> columns, RowFormat format = RowFormat::csv);
  //! One row, as many cells as columns.
  void row(const std::vector<Cell>& cells);
  //! One row of numbers only (the common case), as many as columns.
  void numbers(const std::vector<double>& values);

 private:
  TextOut& out_;
  std::vector<std::string> columns_;
  RowFormat format_;
};

}  // namespace throwkit
