// tk-info: print the header of .tkb files: kind, version, metadata, arrays, checksum status;
// as text, as JSON (--json), or one metadata value (--get KEY).
#include <getopt.h>

#include <algorithm>
#include <optional>
#include <cstdio>
#include <string>

#include "cli/cli.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/utf8.hpp"
#include "throwkit/io/header_json.hpp"
#include "throwkit/io/tkb.hpp"

namespace {

using throwkit::usage_error;
namespace cli = throwkit::cli;
namespace tkb = throwkit::tkb;

void usage(std::FILE* out, const cli::OutputOptions& std_opts) {
  std::fputs(
      "Usage: tk-info [options] FILE...\n"
      "Validate throwkit .tkb files (magic, version, length, CRC-32C checksum, directory) and\n"
      "print, per file, one line per item (greppable by the first word):\n"
      "  file, kind, version, size [bytes], checksum, meta KEY=VALUE, array NAME DTYPE [SHAPE]\n"
      "  [columns A,B,...]. A blank line separates files. FILE '-' reads standard input.\n"
      "  Control characters and bytes that are not UTF-8 are shown as \\xNN, a backslash as \\\\.\n"
      "\n"
      "      --get KEY       print only the value of metadata KEY of the one FILE (exit 1, nothing\n"
      "                      printed, when the file has no such key, as `git config --get`)\n"
      "      --json          print each file's header as one JSON object per line: file, kind,\n"
      "                      version, size, checksum, metadata (values as text), arrays (name,\n"
      "                      dtype, shape, columns)\n",
      out);
  std_opts.help(out);
  std::fputs(
      "\n"
      "A bad file gets its one-line error on stderr and the others are still printed.\n"
      "Exit status: 0 all files valid; 1 --get KEY: no such key; 2 bad command line; 3 at least\n"
      "one file missing, unreadable or invalid.\n"
      "\n"
      "Examples:\n"
      "  tk-info brt.tkb hedgehog.tkb | grep ^array\n"
      "  tk-info --get cap hedgehog.tkb\n"
      "  tk-info --json brt.tkb | python3 -m json.tool\n",
      out);
}

// Text from a file as a terminal gets it: control characters (C0, DEL, the C1 range U+0080 to
// U+009F) and bytes that are not UTF-8 as \xNN, a backslash as \\, so that a crafted file can
// neither drive the terminal nor break the one-item-per-line layout.
std::string printable(const std::string& s) {
  static const char hex[] = "0123456789abcdef";
  std::string out;
  for (size_t i = 0; i < s.size();) {
    const auto u = static_cast<unsigned char>(s[i]);
    const size_t n = throwkit::utf8_length(s, i);
    const bool c1 = n == 2 && u == 0xc2 && static_cast<unsigned char>(s[i + 1]) < 0xa0;
    if (u == '\\') {
      out += "\\\\";
    } else if (n == 0 || u < 0x20 || u == 0x7f || c1) {
      for (size_t k = 0; k < (n ? n : 1); ++k) {
        const auto b = static_cast<unsigned char>(s[i + k]);
        out += "\\x";
        out += hex[b >> 4];
        out += hex[b & 15];
      }
    } else {
      out.append(s, i, n);
    }
    i += n ? n : 1;
  }
  return out;
}

std::string shape_text(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

void print_text(const tkb::File& f) {
  std::printf("file %s\n", printable(f.path()).c_str());
  std::printf("kind %s\n", printable(f.kind()).c_str());
  std::printf("version %u.%u\n", static_cast<unsigned>(f.major()), static_cast<unsigned>(f.minor()));
  std::printf("size %llu\n", static_cast<unsigned long long>(f.size()));
  std::printf("checksum crc32c 0x%08x ok\n", static_cast<unsigned>(f.checksum()));
  for (const auto& kv : f.metadata())
    std::printf("meta %s=%s\n", printable(kv.first).c_str(), printable(kv.second).c_str());
  for (const auto& a : f.arrays()) {
    std::printf("array %s %s %s", printable(a.name).c_str(), tkb::dtype_name(a.dtype), shape_text(a.shape).c_str());
    if (!a.columns.empty()) {
      std::string cols;
      for (const auto& c : a.columns) cols += (cols.empty() ? "" : ",") + c;
      std::printf(" columns %s", printable(cols).c_str());
    }
    std::printf("\n");
  }
}

int body(int argc, char** argv) {
  enum { kGet = 1000, kJson };
  cli::OutputOptions std_opts(nullptr, nullptr);
  cli::OptionParser args("tk-info", {{"get", required_argument, kGet}, {"json", no_argument, kJson}}, {&std_opts},
                         [&](std::FILE* out) { usage(out, std_opts); });
  std::string get_key;
  bool get = false, json = false;
  int c;
  while ((c = args.next(argc, argv)) != -1) {
    switch (c) {
      case kGet: get = true; get_key = args.arg(); break;
      case kJson: json = true; break;
    }
  }
  if (args.done()) return 0;
  if (optind >= argc) throw usage_error("no FILE given (see --help)");
  if (get && json) throw usage_error("--get and --json exclude each other");
  if (get && argc - optind != 1) throw usage_error("--get reads one FILE, got " + std::to_string(argc - optind));
  if (get) {
    const std::optional<std::string> value = tkb::File::open(argv[optind]).meta(get_key);
    if (!value) return 1;  // no such key: nothing printed, as `git config --get`
    std::printf("%s\n", value->c_str());
    return 0;
  }
  int status = 0;
  for (int i = optind; i < argc; ++i) {
    if (i > optind && !json) std::printf("\n");
    try {
      const tkb::File f = tkb::File::open(argv[i]);
      if (json)
        std::printf("%s\n", tkb::header_json(f).c_str());
      else
        print_text(f);
    } catch (const throwkit::Error& e) {
      // Keep stdout and stderr in order when both go to one terminal or log.
      std::fflush(stdout);
      std::fprintf(stderr, "tk-info: %s\n", e.what());
      status = std::max(status, static_cast<int>(e.code()));
    }
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) { return throwkit::cli::run_tool("tk-info", argc, argv, body); }
