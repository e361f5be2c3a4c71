#include "cli/run_tool.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>

#include "throwkit/core/error.hpp"
#include "throwkit/core/value_error.hpp"

namespace throwkit::cli {

namespace {

// Set once a run's error line is out: a failed standard output found afterwards (the same full
// disk that the error was about) adds no second line.
bool reported = false;

void print_error(const char* name, std::string message) {
  reported = true;
  std::fflush(stdout);
  for (char& ch : message)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) ch = '?';
  std::fprintf(stderr, "%s: %s\n", name, message.c_str());
}

}  // namespace

std::string command_line(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    if (i) s += ' ';
    s += argv[i];
  }
  return s;
}

int run_tool(const char* name, int argc, char** argv, int (*body)(int, char**), const FieldFlags& flags) {
  // A closed pipe is a normal end: no SIGPIPE death (exit 141), EPIPE ends the tool with 0.
  std::signal(SIGPIPE, SIG_IGN);
  int status = 0;
  bool stdout_gone = false;  // the reader closed the pipe: nothing more to write or report
  try {
    status = body(argc, argv);
  } catch (const ValueError& e) {
    std::string message = e.what();
    for (const auto& [field, flag] : flags)
      if (field == e.field()) {
        message = flag + ": " + message;
        break;
      }
    print_error(name, message);
    status = static_cast<int>(e.code());
  } catch (const Error& e) {
    if (e.code() == Exit::ok) stdout_gone = true;
    else print_error(name, e.what());
    status = static_cast<int>(e.code());
  } catch (const std::bad_alloc&) {
    print_error(name, "out of memory");
    status = static_cast<int>(Exit::internal);
  } catch (const std::exception& e) {
    print_error(name, std::string("internal error: ") + e.what());
    status = static_cast<int>(Exit::internal);
  }
  // cout shares stdout's buffer: a failed flush through it shows only in cout's state and in
  // ferror(stdout), not in the return value of a later fflush.
  if (stdout_gone) return status;
  std::cout.flush();
  const bool cout_failed = !std::cout;
  errno = 0;
  if (cout_failed || std::fflush(stdout) != 0 || std::ferror(stdout) || std::fclose(stdout) != 0) {
    if (errno == EPIPE) return status;  // the reader has gone: nothing more to say
    if (!reported)
      std::fprintf(stderr, "%s: writing to standard output failed: %s\n", name,
                   errno ? std::strerror(errno) : "write error");
    if (status == 0) status = static_cast<int>(Exit::internal);
  }
  return status;
}

}  // namespace throwkit::cli
