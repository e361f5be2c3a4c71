#include "cli/run_tool.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>

#include "throwkit/core/error.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/io/output_set.hpp"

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
  // The run's file outputs commit together once it has succeeded (0, or 1 with its rows);
  // any failure, standard output's included, removes them all (io/output_set.hpp). A reader
  // that closed the pipe is a normal end: the outputs complete by then are committed.
  OutputSet outputs;
  const auto commit = [&] {
    if (status != static_cast<int>(Exit::ok) && status != static_cast<int>(Exit::no_solution)) return;
    try {
      outputs.commit();
    } catch (const Error& e) {
      print_error(name, e.what());
      status = static_cast<int>(e.code());
    }
  };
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
  if (stdout_gone) {
    commit();
    return status;
  }
  std::cout.flush();
  const bool cout_failed = !std::cout;
  errno = 0;
  if (cout_failed || std::fflush(stdout) != 0 || std::ferror(stdout) || std::fclose(stdout) != 0) {
    if (errno == EPIPE) {  // the reader has gone: nothing more to say
      commit();
      return status;
    }
    if (!reported)
      std::fprintf(stderr, "%s: writing to standard output failed: %s\n", name,
                   errno ? std::strerror(errno) : "write error");
    if (status == 0) status = static_cast<int>(Exit::internal);
  }
  commit();
  return status;
}

}  // namespace throwkit::cli
