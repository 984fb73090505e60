// Outputs: only regular files are replaced, their mode is kept, an input is never overwritten,
// several files are written all or none, and no temporary file is left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "aip/support/output.hpp"

namespace aip::support {
namespace {

namespace fs = std::filesystem;

class Output : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aip-output-test-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string read(const std::string& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void write(const std::string& p, const std::string& text) { std::ofstream(p) << text; }
  /// The names in the folder, sorted: a temporary file left behind shows here.
  std::string listing() const {
    std::vector<std::string> names;
    for (const fs::directory_entry& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    std::string out;
    for (const std::string& n : names) out += n + " ";
    return out;
  }

  fs::path dir_;
};

TEST_F(Output, ANewFileGetsTheModeTheUmaskGives) {
  mode_t old = ::umask(027);
  auto failure = write_file_atomically(path("new.txt"), "x\n");
  ::umask(old);
  ASSERT_FALSE(failure) << *failure;
  struct stat st {};
  ASSERT_EQ(::stat(path("new.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640U);
  EXPECT_EQ(read(path("new.txt")), "x\n");
}

TEST_F(Output, AnExistingFileKeepsItsMode) {
  write(path("secret.txt"), "old\n");
  ASSERT_EQ(::chmod(path("secret.txt").c_str(), 0600), 0);
  ASSERT_FALSE(write_file_atomically(path("secret.txt"), "new\n"));
  struct stat st {};
  ASSERT_EQ(::stat(path("secret.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600U);
  EXPECT_EQ(read(path("secret.txt")), "new\n");
  EXPECT_EQ(listing(), "secret.txt ");
}

TEST_F(Output, ADeviceAFifoAndADirectoryAreRefused) {
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0644), 0);
  fs::create_directory(path("folder"));
  auto fifo = write_file_atomically(path("pipe"), "x");
  ASSERT_TRUE(fifo);
  EXPECT_NE(fifo->find("FIFO"), std::string::npos) << *fifo;
  auto folder = write_file_atomically(path("folder"), "x");
  ASSERT_TRUE(folder);
  EXPECT_NE(folder->find("directory"), std::string::npos) << *folder;
  auto device = write_file_atomically("/dev/null", "x");
  ASSERT_TRUE(device);
  EXPECT_NE(device->find("device"), std::string::npos) << *device;
  struct stat st {};
  ASSERT_EQ(::lstat(path("pipe").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  ASSERT_EQ(::lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(listing(), "folder pipe ");
}

TEST_F(Output, ASymbolicLinkIsFollowedAndKept) {
  write(path("real.txt"), "old\n");
  fs::create_symlink("real.txt", path("link.txt"));
  ASSERT_FALSE(write_file_atomically(path("link.txt"), "new\n"));
  EXPECT_TRUE(fs::is_symlink(path("link.txt")));
  EXPECT_EQ(read(path("real.txt")), "new\n");
  fs::create_symlink("nowhere.txt", path("dangling.txt"));
  auto dangling = write_file_atomically(path("dangling.txt"), "x");
  ASSERT_TRUE(dangling);
  EXPECT_NE(dangling->find("symbolic link to nothing"), std::string::npos) << *dangling;
  EXPECT_EQ(listing(), "dangling.txt link.txt real.txt ");
}

TEST_F(Output, AnInputIsNotReplacedUnderAnyOfItsNames) {
  write(path("in.net"), "a [<] b\n");
  fs::create_hard_link(path("in.net"), path("alias.net"));
  auto same = write_file_atomically(path("in.net"), "x", {path("in.net")});
  ASSERT_TRUE(same);
  EXPECT_NE(same->find("input"), std::string::npos) << *same;
  EXPECT_TRUE(write_file_atomically(path("alias.net"), "x", {path("in.net")}));
  EXPECT_EQ(read(path("in.net")), "a [<] b\n");
  EXPECT_FALSE(write_file_atomically(path("out.net"), "x", {path("in.net"), "-", "<stdin>"}));
}

TEST_F(Output, SeveralFilesAreWrittenAllOrNone) {
  write(path("page.html"), "old page");
  write(path("page.commands.json"), "old stream");
  // The second one cannot be written (its folder is missing): the first stays as it was.
  auto failure = write_files_atomically({{path("page.commands.json"), "new stream"}, {path("gone/page.html"), "p"}});
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->path, path("gone/page.html"));
  EXPECT_EQ(read(path("page.commands.json")), "old stream");
  // A refused target anywhere in the list: nothing written either.
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0644), 0);
  EXPECT_TRUE(write_files_atomically({{path("page.html"), "new page"}, {path("fifo"), "x"}}));
  EXPECT_EQ(read(path("page.html")), "old page");
  // Both written.
  ASSERT_FALSE(write_files_atomically({{path("page.html"), "new page"}, {path("page.commands.json"), "new stream"}}));
  EXPECT_EQ(read(path("page.html")), "new page");
  EXPECT_EQ(read(path("page.commands.json")), "new stream");
  EXPECT_EQ(listing(), "fifo page.commands.json page.html ");
}

TEST_F(Output, RegisteredTemporaryFilesAreRemovedOnRequest) {
  write(path("speech.wav.tmp"), "RIFF");
  int slot = remember_temporary_file(path("speech.wav.tmp"));
  ASSERT_GE(slot, 0);
  remove_temporary_files();
  EXPECT_FALSE(fs::exists(path("speech.wav.tmp")));
  forget_temporary_file(slot);
  write(path("kept"), "x");
  remove_temporary_files();  // a forgotten slot removes nothing
  EXPECT_TRUE(fs::exists(path("kept")));
}

}  // namespace
}  // namespace aip::support
