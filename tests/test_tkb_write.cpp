// Atomic writes, temp names and stale temps, interrupt cleanup, reading files through mmap and stdin paths, .npy headers.
#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <dirent.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "throwkit/io/atomic_file.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/interrupt.hpp"
#include "throwkit/io/npy.hpp"
#include "throwkit/io/tkb.hpp"

namespace tkb = throwkit::tkb;
using throwkit::Error;
using throwkit::Exit;

namespace {

// A fresh empty directory per test, removed (with its files) afterwards.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/throwkit-test-XXXXXX";
    path_ = ::mkdtemp(tmpl);
  }
  ~TempDir() {
    for (const auto& f : files()) ::unlink((path_ + "/" + f).c_str());
    ::rmdir(path_.c_str());
  }
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    if (DIR* d = ::opendir(path_.c_str())) {
      while (dirent* e = ::readdir(d))
        if (std::strcmp(e->d_name, ".") && std::strcmp(e->d_name, "..")) out.push_back(e->d_name);
      ::closedir(d);
    }
    return out;
  }

 private:
  std::string path_;
};

std::vector<uint8_t> slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

tkb::Writer sample(double scale) {
  tkb::Writer w(tkb::kKindBrt);
  w.set_meta("scale", scale);
  std::vector<double> v(1000);
  for (size_t i = 0; i < v.size(); ++i) v[i] = scale * static_cast<double>(i);
  w.add_array("v", v.data(), {250, 4}, {"a", "b", "c", "d"});
  std::vector<float> f(3, 1.5f);
  w.add_array("f", f.data(), {3});
  return w;
}

// Runs f in a child process; returns the raw wait status.
template <class F>
int in_child(F f) {
  std::fflush(nullptr);
  pid_t pid = ::fork();
  if (pid == 0) {
    f();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

}  // namespace

TEST(TkbWrite, WritesAtomicallyAndLeavesNoTempFile) {
  TempDir dir;
  const std::string out = dir.file("out.tkb");
  sample(1).write(out);
  EXPECT_EQ(dir.files(), std::vector<std::string>{"out.tkb"});
  EXPECT_EQ(slurp(out), sample(1).bytes());
  sample(2).write(out);  // replaces an existing file
  EXPECT_EQ(dir.files(), std::vector<std::string>{"out.tkb"});
  tkb::File f = tkb::File::open(out, tkb::kKindBrt);
  EXPECT_EQ(f.meta_double("scale"), 2.0);
  EXPECT_EQ(f.size(), slurp(out).size());
}

// The temp names (issue 28): a file or link planted at the name the writer draws is never
// opened; the writer draws another random part, the link's target stays as it was.
uint64_t g_draws = 0;
uint64_t counting_random() { return ++g_draws; }

TEST(TkbWrite, PlantedLinkOrFileAtTheTempNameIsNeverOpened) {
  TempDir dir;
  const std::string out = dir.file("out.tkb"), victim = dir.file("victim");
  std::ofstream(victim) << "keep";
  g_draws = 0;
  throwkit::detail::set_temp_random_source(counting_random);
  ASSERT_EQ(::symlink(victim.c_str(), throwkit::temp_path_for(out, 1).c_str()), 0);       // to a file
  ASSERT_EQ(::symlink(dir.file("nowhere").c_str(), throwkit::temp_path_for(out, 2).c_str()), 0);  // dangling
  std::ofstream(throwkit::temp_path_for(out, 3)) << "someone's";
  sample(1).write(out);
  throwkit::detail::set_temp_random_source(nullptr);
  EXPECT_EQ(g_draws, 4u);
  EXPECT_EQ(slurp(out), sample(1).bytes());
  EXPECT_EQ(slurp(victim), (std::vector<uint8_t>{'k', 'e', 'e', 'p'}));
  EXPECT_EQ(slurp(throwkit::temp_path_for(out, 3)), (std::vector<uint8_t>{'s', 'o', 'm', 'e', 'o', 'n', 'e', '\'', 's'}));
  EXPECT_EQ(dir.files().size(), 5u);  // out, victim and the three planted names, nothing else
  EXPECT_FALSE(std::ifstream(dir.file("nowhere")).good());
}

TEST(TkbWrite, TempNameFitsNameMaxWithHostPidAndRandomPart) {
  const std::string pid = std::to_string(::getpid());
  const std::string t = throwkit::temp_path_for("/tmp/out.csv", 0xabcdef123456);
  EXPECT_EQ(t.rfind("/tmp/out.csv.tmp.", 0), 0u) << t;
  EXPECT_NE(t.find("." + pid + ".abcdef123456"), std::string::npos) << t;
  EXPECT_EQ(t.size() - t.rfind(pid) - pid.size(), 13u) << t;
  for (size_t n : {200, 254, 255}) {
    std::string name(n - 4, 'a');
    name += "\xc3\xa9.tkb";  // a two-byte character where the cut may fall
    name = name.substr(name.size() - n);
    const std::string tmp = throwkit::temp_path_for("/tmp/" + name, 1);
    const std::string base = tmp.substr(5);
    EXPECT_LE(base.size(), 255u) << n;
    EXPECT_NE(base.find(".tmp."), std::string::npos);
    EXPECT_NE(static_cast<unsigned char>(base[base.find(".tmp.") - 1]), 0xc3u) << "cut inside a character";
  }
  TempDir dir;
  const std::string longest = dir.file(std::string(255, 'n'));
  throwkit::write_file_atomic(longest, [](const throwkit::ByteSink& s) { s(reinterpret_cast<const uint8_t*>("x"), 1); });
  EXPECT_EQ(dir.files(), std::vector<std::string>{std::string(255, 'n')});
}

TEST(TkbWrite, StaleTempsAreRemovedOnlyWhenThisHostsDeadAndOld) {
  TempDir dir;
  // a process that is gone
  pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string mine = throwkit::temp_path_for(dir.file("o.csv"), 7);  // this host, this PID
  const std::string tail = mine.substr(mine.find(".tmp."));
  const std::string host = tail.substr(5, tail.find('.', 5) - 5);
  auto name = [&](const std::string& h, long pid, char r = 'a') {
    return "o.csv.tmp." + h + "." + std::to_string(pid) + ".00000000000" + r;
  };
  const std::string stale = name(host, dead), other_host = name(host + "x", dead), alive = name(host, ::getppid()),
                    young = name(host, dead, 'c');
  for (const std::string& f : {stale, other_host, alive, young}) std::ofstream(dir.file(f)) << "t";
  const std::string link = "l" + name(host, dead, 'b');
  ASSERT_EQ(::symlink("o.csv", dir.file(link).c_str()), 0);
  const std::string old = "touch -h -d '2 hours ago' ";
  for (const std::string& f : {stale, other_host, alive, link})
    ASSERT_EQ(std::system((old + "'" + dir.file(f) + "'").c_str()), 0);
  EXPECT_EQ(throwkit::remove_stale_temps(dir.path()), 1);
  std::vector<std::string> left = dir.files(), want = {other_host, alive, young, link};
  std::sort(left.begin(), left.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(left, want);
  // every write does it in its output's folder
  std::ofstream(dir.file(stale)) << "t";
  ASSERT_EQ(std::system((old + "'" + dir.file(stale) + "'").c_str()), 0);
  sample(1).write(dir.file("o.tkb"));
  EXPECT_FALSE(std::ifstream(dir.file(stale)).good());
}

TEST(TkbWrite, OpenMapsPayloadsAlignedAndReadable) {
  TempDir dir;
  const std::string out = dir.file("m.tkb");
  sample(0.5).write(out);
  tkb::File f = tkb::File::open(out);
  auto m = f.matrix<double>("v");
  ASSERT_EQ(m.rows(), 250);
  ASSERT_EQ(m.cols(), 4);
  EXPECT_EQ(m(10, 3), 0.5 * 43);
  for (const auto& a : f.arrays()) EXPECT_EQ(reinterpret_cast<uintptr_t>(f.payload(a)) % 64, 0u) << a.name;
  tkb::File moved = std::move(f);  // views stay valid in the moved-to object
  EXPECT_EQ(moved.matrix<double>("v")(249, 0), 0.5 * 996);
}

TEST(TkbWrite, OpenErrorsNameTheFile) {
  TempDir dir;
  auto msg = [](const std::string& p) {
    try {
      tkb::File::open(p);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), Exit::bad_input);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(msg(dir.file("absent.tkb")), dir.file("absent.tkb") + ": cannot open: No such file or directory");
  EXPECT_EQ(msg(dir.path()), dir.path() + ": is a directory, not a throwkit file");
  std::ofstream(dir.file("empty.tkb")).close();
  EXPECT_EQ(msg(dir.file("empty.tkb")), dir.file("empty.tkb") + ": empty file, not a throwkit file");
}

TEST(TkbWrite, MissingDirectoryFailsWithExit4AndLeavesNothing) {
  TempDir dir;
  const std::string out = dir.file("no/such/dir/out.tkb");
  try {
    sample(1).write(out);
    FAIL() << "write into a missing directory succeeded";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::internal);
    EXPECT_EQ(std::string(e.what()).rfind(out + ": ", 0), 0u) << e.what();
  }
  EXPECT_TRUE(dir.files().empty());
}

TEST(TkbWrite, FailedProducerRemovesTempAndKeepsOldFile) {
  TempDir dir;
  const std::string out = dir.file("keep.tkb");
  sample(1).write(out);
  const auto before = slurp(out);
  EXPECT_THROW(throwkit::write_file_atomic(out,
                                           [](const throwkit::ByteSink& sink) {
                                             std::vector<uint8_t> junk(3 << 20, 7);  // past the buffer
                                             sink(junk.data(), junk.size());
                                             throw throwkit::internal_error("producer failed");
                                           }),
               Error);
  EXPECT_EQ(dir.files(), std::vector<std::string>{"keep.tkb"});
  EXPECT_EQ(slurp(out), before);
}

TEST(TkbWrite, InterruptDuringWriteRemovesTempFile) {
  for (int sig : {SIGINT, SIGTERM}) {
    TempDir dir;
    const std::string out = dir.file("int.tkb");
    int status = in_child([&] {
      throwkit::write_file_atomic(out, [&](const throwkit::ByteSink& sink) {
        std::vector<uint8_t> part(3 << 20, 1);  // flushed to the temp file before the signal
        sink(part.data(), part.size());
        ::raise(sig);
      });
    });
    EXPECT_TRUE(WIFSIGNALED(status)) << "status " << status;
    if (WIFSIGNALED(status)) {
      EXPECT_EQ(WTERMSIG(status), sig);  // default action re-raised
    }
    EXPECT_TRUE(dir.files().empty()) << dir.files().size() << " files left, first " << dir.files()[0];
  }
}

TEST(TkbWrite, InterruptHandlerRespectsIgnoredSignals) {
  TempDir dir;
  const std::string tmp = dir.file("x.tmp");
  int status = in_child([&] {
    std::signal(SIGINT, SIG_IGN);  // as under nohup
    throwkit::interrupt::install_handlers();
    std::ofstream(tmp).put('x');
    throwkit::interrupt::register_temp(tmp);
    ::raise(SIGINT);
  });
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(dir.files(), std::vector<std::string>{"x.tmp"});
}

TEST(TkbWrite, UnregisteredTempSurvivesInterrupt) {
  TempDir dir;
  const std::string a = dir.file("a.tmp"), b = dir.file("b.tmp");
  int status = in_child([&] {
    throwkit::interrupt::install_handlers();
    throwkit::interrupt::install_handlers();  // idempotent
    std::ofstream(a).put('a');
    std::ofstream(b).put('b');
    int sa = throwkit::interrupt::register_temp(a);
    int sb = throwkit::interrupt::register_temp(b);
    if (sa < 0 || sb < 0 || sa == sb) ::_exit(9);
    throwkit::interrupt::unregister_temp(sb);
    ::raise(SIGTERM);
  });
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_EQ(dir.files(), std::vector<std::string>{"b.tmp"});
}

TEST(Npy, HeaderIsAlignedV1WithDescrAndShape) {
  struct Case {
    tkb::DType t;
    std::vector<int64_t> shape;
    std::string descr, shape_text;
  };
  const std::vector<Case> cases = {{tkb::DType::f64, {3, 4}, "<f8", "(3, 4)"},
                                   {tkb::DType::f32, {5}, "<f4", "(5,)"},
                                   {tkb::DType::i32, {}, "<i4", "()"},
                                   {tkb::DType::i64, {0, 2, 1}, "<i8", "(0, 2, 1)"},
                                   {tkb::DType::u8, {7}, "|u1", "(7,)"}};
  for (const auto& c : cases) {
    std::vector<uint8_t> h = throwkit::npy::header(c.t, c.shape);
    ASSERT_GE(h.size(), 10u);
    EXPECT_EQ(h.size() % 64, 0u);
    EXPECT_EQ(std::memcmp(h.data(), "\x93NUMPY\x01\x00", 8), 0);
    EXPECT_EQ(size_t(h[8]) | size_t(h[9]) << 8, h.size() - 10);
    std::string dict(h.begin() + 10, h.end());
    EXPECT_EQ(dict.back(), '\n');
    EXPECT_EQ(dict.rfind("{'descr': '" + c.descr + "', 'fortran_order': False, 'shape': " + c.shape_text + ", }", 0), 0u)
        << dict;
  }
}

TEST(Npy, WriteIsHeaderPlusRawData) {
  TempDir dir;
  const int32_t v[6] = {1, -2, 3, -4, 5, -6};
  throwkit::npy::write(dir.file("v.npy"), tkb::DType::i32, {2, 3}, reinterpret_cast<const uint8_t*>(v));
  auto bytes = slurp(dir.file("v.npy"));
  auto h = throwkit::npy::header(tkb::DType::i32, {2, 3});
  ASSERT_EQ(bytes.size(), h.size() + sizeof v);
  EXPECT_TRUE(std::equal(h.begin(), h.end(), bytes.begin()));
  EXPECT_EQ(std::memcmp(bytes.data() + h.size(), v, sizeof v), 0);
  EXPECT_EQ(dir.files(), std::vector<std::string>{"v.npy"});
}
