// tk-dump: export one array of a .tkb file as CSV (default), JSON Lines or a NumPy .npy file;
// a gridded array (a hedgehog's vmax, config, dq_max) one row per cell with its key columns.
#include <getopt.h>

#include <cstdio>
#include <string>

#include "cli/cli.hpp"
#include "cli/file_kinds.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/io/array_rows.hpp"
#include "throwkit/io/atomic_file.hpp"
#include "throwkit/io/npy.hpp"
#include "throwkit/io/row_writer.hpp"
#include "throwkit/io/tkb.hpp"

namespace {

using throwkit::usage_error;
namespace cli = throwkit::cli;
namespace tkb = throwkit::tkb;

enum class DumpFormat { csv, jsonl, npy };
const cli::Choices<DumpFormat> kFormats({{"csv", DumpFormat::csv}, {"jsonl", DumpFormat::jsonl}, {"npy", DumpFormat::npy}});

void usage(std::FILE* out, const cli::OutputOptions& std_opts) {
  std::fputs(
      "Usage: tk-dump [options] FILE ARRAY\n"
      "Export array ARRAY of the .tkb file FILE ('-' = standard input).\n"
      "CSV: a header line, then one row per line: a 2-D array row by row; a 1-D array one value\n"
      "per line (one row if it has column names); a scalar one line; higher ranks flattened to\n"
      "rows of the last axis. The header is the stored column names, else ARRAY (1-D, scalar)\n"
      "or c0,c1,... A gridded array (a hedgehog's vmax, config, dq_max) is written, by default,\n"
      "one row per grid cell with its key columns first: d,z,phi,gamma[,k],vmax (d only for a\n"
      "fixed-base hedgehog, k when it keeps K > 1 configurations per cell), the key values read\n"
      "from the file's axis arrays. Numbers are the shortest text that reads back bit for bit.\n"
      "JSON Lines: one object per row, keys as the CSV header; inf and nan are null.\n"
      "\n"
      "      --format F      csv, jsonl or npy [csv]; npy writes a NumPy .npy file (format 1.0,\n"
      "                      little-endian, C order; needs -o); in --long an array with column\n"
      "                      names or key columns is a structured array of the rows, the\n"
      "                      columns its named fields (--wide: the array as stored)\n"
      "      --csv           alias of --format csv\n"
      "      --npy           alias of --format npy\n"
      "      --long          gridded arrays one row per cell with key columns [default]\n"
      "      --wide          the array as it is stored (rows of its last axis, no key columns)\n",
      out);
  std_opts.help(out);
  std::fputs(
      "\n"
      "Exit status: 0 written; 2 bad command line; 3 FILE missing, invalid or without ARRAY;\n"
      "4 write failure (nothing is left under the output name).\n"
      "\n"
      "Examples:\n"
      "  tk-dump brt.tkb states | head\n"
      "  tk-dump brt.tkb states --npy -o states.npy\n"
      "  tk-dump hedgehog.tkb vmax --format jsonl -o vmax.jsonl\n",
      out);
}

int body(int argc, char** argv) {
  enum { kCsv = 1000, kNpy, kFormat, kLong, kWide };
  cli::OutputOptions std_opts("output file, written atomically; '-' = stdout [- for CSV, JSON Lines]", nullptr);
  cli::OptionParser args("tk-dump",
                         {{"csv", no_argument, kCsv},
                          {"npy", no_argument, kNpy},
                          {"format", required_argument, kFormat},
                          {"long", no_argument, kLong},
                          {"wide", no_argument, kWide}},
                         {&std_opts}, [&](std::FILE* out) { usage(out, std_opts); });
  DumpFormat format = DumpFormat::csv;
  int formats_given = 0, layouts_given = 0;
  tkb::ArrayLayout layout = tkb::ArrayLayout::long_rows;
  int c;
  while ((c = args.next(argc, argv)) != -1) {
    switch (c) {
      case kCsv: format = DumpFormat::csv; ++formats_given; break;
      case kNpy: format = DumpFormat::npy; ++formats_given; break;
      case kFormat: format = kFormats.parse("--format", args.arg()); ++formats_given; break;
      case kLong: layout = tkb::ArrayLayout::long_rows; ++layouts_given; break;
      case kWide: layout = tkb::ArrayLayout::wide; ++layouts_given; break;
    }
  }
  if (args.done()) return 0;
  std::string output = std_opts.output;
  if (formats_given > 1) throw usage_error("--csv, --npy and --format exclude each other (give one)");
  if (layouts_given > 1) throw usage_error("--long and --wide exclude each other");
  if (argc - optind != 2) throw usage_error("need FILE and ARRAY (see --help)");
  const bool npy = format == DumpFormat::npy;
  if (npy && output.empty()) throw usage_error("--npy needs -o FILE ('-o -' for stdout)");
  if (output.empty()) output = "-";
  const std::string file = argv[optind], name = argv[optind + 1];
  cli::refuse_overwriting_input("-o", output, file);
  if (npy) cli::refuse_binary_to_terminal("-o", output, ".npy");

  const tkb::File f = tkb::File::open(file);
  // require() of a missing array throws the shared "missing array" message.
  const tkb::ArrayInfo& a = f.find(name) ? *f.find(name) : f.require(name, tkb::DType::f64);
  const tkb::Schema* schema = cli::schema_of_kind(f.kind());
  const tkb::ArraySpec* spec = schema ? schema->array(name) : nullptr;
  const tkb::ArrayRows rows = tkb::array_rows(f, a, layout, spec ? spec->axes : std::vector<tkb::AxisSpec>{});
  // .npy: named fields (a structured array) whenever there are names to keep, in --long.
  const bool plain_npy = layout == tkb::ArrayLayout::wide || (rows.keys.empty() && a.columns.empty());
  if (npy && plain_npy) {
    throwkit::npy::write(output, a.dtype, a.shape, f.payload(a));
  } else if (npy) {
    const tkb::Records rec = tkb::pack_records(f, rows);
    throwkit::npy::write_records(output, rec.fields, rows.rows, rec.bytes);
  } else {
    const auto row_format = format == DumpFormat::jsonl ? throwkit::RowFormat::jsonl : throwkit::RowFormat::csv;
    throwkit::write_file_atomic(output, [&](const throwkit::ByteSink& sink) {
      throwkit::TextOut out(sink);
      throwkit::RowWriter writer(out, rows.columns(), row_format);
      tkb::write_rows(f, rows, writer);
      out.flush();
    });
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return throwkit::cli::run_tool("tk-dump", argc, argv, body); }
