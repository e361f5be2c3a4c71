#include "throwkit/io/row_writer.hpp"

#include <utility>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/io/json_text.hpp"

namespace throwkit {

namespace {

std::string csv_text(const Cell& c) {
  switch (c.kind) {
    case Cell::Kind::number: return format_double(c.number);
    case Cell::Kind::integer: return std::to_string(c.integer);
    case Cell::Kind::text: return c.text;
    case Cell::Kind::none: break;
  }
  return "";
}

std::string json_text(const Cell& c) {
  switch (c.kind) {
    case Cell::Kind::number: return json_number(c.number);
    case Cell::Kind::integer: return std::to_string(c.integer);
    case Cell::Kind::text: return json_string(c.text);
    case Cell::Kind::none: break;
  }
  return "null";
}

}  // namespace

const char* row_format_name(RowFormat f) { return f == RowFormat::jsonl ? "jsonl" : "csv"; }

Cell Cell::of_integer(long long v) {
  Cell c;
  c.kind = Kind::integer;
  c.integer = v;
  return c;
}

std::string comma_free(std::string s) {
  for (char& ch : s)
    if (ch == ',' || ch == '"' || ch == '\n' || ch == '\r') ch = ch == ',' ? ';' : ' ';
  return s;
}

Cell Cell::of_reason(std::string v) { return of_text(comma_free(std::move(v))); }

Cell Cell::of_text(std::string v) {
  Cell c;
  c.kind = Kind::text;
  c.text = std::move(v);
  return c;
}

RowWriter::RowWriter(TextOut& out, std::vector<std::string> columns, RowFormat format)
    : out_(out), columns_(std::move(columns)), format_(format) {
  if (format_ != RowFormat::csv) return;
  std::string header;
  for (size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i];
  out_.text(header + '\n');
}

void RowWriter::row(const std::vector<Cell>& cells) {
  if (cells.size() != columns_.size())
    throw internal_error("row of " + std::to_string(cells.size()) + " cells for " +
                         std::to_string(columns_.size()) + " columns");
  std::string line;
  if (format_ == RowFormat::csv) {
    for (size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + csv_text(cells[i]);
  } else {
    line = "{";
    for (size_t i = 0; i < cells.size(); ++i)
      line += (i ? ",\"" : "\"") + columns_[i] + "\":" + json_text(cells[i]);
    line += '}';
  }
  out_.text(line + '\n');
}

void RowWriter::numbers(const std::vector<double>& values) {
  if (format_ == RowFormat::jsonl) {
    row(std::vector<Cell>(values.begin(), values.end()));
    return;
  }
  if (values.size() != columns_.size())
    throw internal_error("row of " + std::to_string(values.size()) + " numbers for " +
                         std::to_string(columns_.size()) + " columns");
  std::string line;
  for (size_t i = 0; i < values.size(); ++i) line += (i ? "," : "") + format_double(values[i]);
  out_.text(line + '\n');
}

}  // namespace throwkit
