#include "cli/row_formats.hpp"

namespace throwkit::cli {

const Choices<RowFormat>& row_formats() {
  static const Choices<RowFormat> c({RowFormat::csv, RowFormat::jsonl}, row_format_name);
  return c;
}

}  // namespace throwkit::cli
