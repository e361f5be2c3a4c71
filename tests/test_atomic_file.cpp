// write_file_atomic on outputs that are not plain files: a symlink keeps being a link to the
// rewritten target, a character device (/dev/null) and a FIFO are written in place.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "throwkit/core/error.hpp"
#include "throwkit/io/atomic_file.hpp"

namespace {

void write_text(const std::string& path, const std::string& text) {
  throwkit::write_file_atomic(path, [&](const throwkit::ByteSink& sink) {
    sink(reinterpret_cast<const uint8_t*>(text.data()), text.size());
  });
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string temp_dir() {
  char tmpl[] = "/tmp/tk_atomic_XXXXXX";
  return ::mkdtemp(tmpl);
}

TEST(AtomicFile, SymlinkTargetIsReplacedAndTheLinkStays) {
  const std::string dir = temp_dir(), target = dir + "/target.txt", link = dir + "/link.txt";
  write_text(target, "old");
  ASSERT_EQ(::symlink(target.c_str(), link.c_str()), 0);
  write_text(link, "new");
  struct stat st;
  ASSERT_EQ(::lstat(link.c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(read_text(target), "new");
  std::system(("rm -rf " + dir).c_str());
}

TEST(AtomicFile, DanglingSymlinkCreatesItsTargetAndStaysALink) {
  const std::string dir = temp_dir(), link = dir + "/link.txt";
  ASSERT_EQ(::mkdir((dir + "/sub").c_str(), 0700), 0);
  ASSERT_EQ(::symlink("sub/../sub/new.txt", link.c_str()), 0);  // relative: to the link's folder
  write_text(link, "created");
  struct stat st;
  ASSERT_EQ(::lstat(link.c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(read_text(dir + "/sub/new.txt"), "created");
  std::system(("rm -rf " + dir).c_str());
}

TEST(AtomicFile, SymlinkIntoAMissingFolderIsRefusedAndStays) {
  const std::string dir = temp_dir(), link = dir + "/link.txt";
  ASSERT_EQ(::symlink((dir + "/missing/x.txt").c_str(), link.c_str()), 0);
  EXPECT_THROW(throwkit::require_writable_folder(link), throwkit::Error);
  EXPECT_THROW(write_text(link, "x"), throwkit::Error);
  struct stat st;
  ASSERT_EQ(::lstat(link.c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  std::system(("rm -rf " + dir).c_str());
}

TEST(AtomicFile, CharacterDeviceIsWrittenInPlace) {
  write_text("/dev/null", "discarded");
  struct stat st;
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  throwkit::require_writable_folder("/dev/null");  // no throw
}

TEST(AtomicFile, FifoIsWrittenInPlace) {
  const std::string dir = temp_dir(), fifo = dir + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = read_text(fifo); });
  write_text(fifo, "through the pipe");
  reader.join();
  EXPECT_EQ(got, "through the pipe");
  struct stat st;
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  std::system(("rm -rf " + dir).c_str());
}

TEST(AtomicFile, FolderIsRefused) {
  EXPECT_THROW(write_text("/tmp", "x"), throwkit::Error);
}

}  // namespace
