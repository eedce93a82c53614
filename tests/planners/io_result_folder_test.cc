// Result folders and atomic files (core/io/result_folder.h, atomic_file.h): what may be
// replaced, what is refused, and that a replaced set is whole.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "riskplan/core/io/atomic_file.h"
#include "riskplan/core/io/result_folder.h"
#include "riskplan/core/io/temporaries.h"

namespace riskplan {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class ResultFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("riskplan-result-folder-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string Path(const std::string& name) const { return (root_ / name).string(); }
  static std::string Read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void Write(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
  }
  // Writes one result set "<name>.csv" holding `text` into `dir`.
  static bool WriteSet(const std::string& dir, bool overwrite, const std::string& text,
                       std::string* error) {
    ResultFolder folder;
    if (!folder.Open(dir, overwrite, "--out", error)) return false;
    if (!WriteFileAtomically(folder.temp_path() + "/table.csv", text, error)) return false;
    return folder.Commit(error);
  }
  std::size_t Entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(root_), {}));
  }
  fs::path root_;
};

TEST_F(ResultFolderTest, NewFolderAppearsOnlyAtCommitWithItsMarker) {
  std::string error;
  ResultFolder folder;
  ASSERT_TRUE(folder.Open(Path("a/b/out"), false, "--out", &error)) << error;
  ASSERT_TRUE(WriteFileAtomically(folder.temp_path() + "/t.csv", "1\n", &error)) << error;
  EXPECT_FALSE(fs::exists(Path("a/b/out")));
  EXPECT_EQ(folder.FinalName(folder.temp_path() + "/t.csv"), Path("a/b/out") + "/t.csv");
  ASSERT_TRUE(folder.Commit(&error)) << error;
  EXPECT_EQ(Read(Path("a/b/out/t.csv")), "1\n");
  EXPECT_TRUE(fs::is_regular_file(Path("a/b/out/") + kResultFolderMarker));
  EXPECT_EQ(std::distance(fs::directory_iterator(Path("a/b")), {}), 1) << "no temporary left";
}

TEST_F(ResultFolderTest, AbandonedFolderRemovesItsTemporaryAndTheParentsItMade) {
  std::string error;
  {
    ResultFolder folder;
    ASSERT_TRUE(folder.Open(Path("x/y/out"), false, "--out", &error)) << error;
    Write(folder.temp_path() + "/partial.csv", "half");
  }
  EXPECT_EQ(Entries(), 0u) << "neither --out, its temporary nor the parents made for it remain";
}

TEST_F(ResultFolderTest, MarkedFolderIsReplacedWholeOnlyWithOverwrite) {
  std::string error;
  ASSERT_TRUE(WriteSet(Path("out"), false, "old\n", &error)) << error;
  Write(Path("out/extra.csv"), "from the old set");
  EXPECT_FALSE(WriteSet(Path("out"), false, "new\n", &error));
  EXPECT_THAT(error, HasSubstr("already holds results"));
  EXPECT_EQ(Read(Path("out/table.csv")), "old\n");
  ASSERT_TRUE(WriteSet(Path("out"), true, "new\n", &error)) << error;
  EXPECT_EQ(Read(Path("out/table.csv")), "new\n");
  EXPECT_FALSE(fs::exists(Path("out/extra.csv"))) << "the old set is replaced as a whole";
  EXPECT_EQ(Entries(), 1u) << "the old set and the temporary are gone";
}

TEST_F(ResultFolderTest, FoldersRiskplanDidNotWriteAreRefusedEvenWithOverwrite) {
  std::string error;
  fs::create_directories(Path("thesis"));
  Write(Path("thesis/thesis.tex"), "chapter 1");
  EXPECT_FALSE(WriteSet(Path("thesis"), true, "x", &error));
  EXPECT_THAT(error, HasSubstr("holds files riskplan did not write"));
  EXPECT_EQ(Read(Path("thesis/thesis.tex")), "chapter 1");

  Write(Path("plain"), "text");
  EXPECT_FALSE(WriteSet(Path("plain"), true, "x", &error));
  EXPECT_THAT(error, HasSubstr("is not a folder"));
  ASSERT_TRUE(WriteSet(Path("real"), false, "x", &error)) << error;
  fs::create_directory_symlink(Path("real"), Path("link"));
  EXPECT_FALSE(WriteSet(Path("link"), true, "y", &error));
  EXPECT_THAT(error, HasSubstr("symbolic link"));
  EXPECT_EQ(Read(Path("real/table.csv")), "x");

  for (const std::string& bad : {std::string("/"), std::string("."), std::string(".."),
                                 Path("real") + "/.", fs::current_path().string()}) {
    EXPECT_FALSE(CheckResultFolder(bad, true, "--out").empty()) << bad;
  }
  fs::create_directories(Path("empty"));
  EXPECT_TRUE(WriteSet(Path("empty"), false, "z", &error)) << "an empty folder may be used";
}

TEST_F(ResultFolderTest, AtomicWriterRefusesLinksDevicesAndFifos) {
  std::string error;
  Write(Path("target"), "kept");
  fs::create_symlink(Path("target"), Path("link"));
  EXPECT_FALSE(WriteFileAtomically(Path("link"), "x", &error));
  EXPECT_THAT(error, HasSubstr("is a symbolic link"));
  EXPECT_EQ(Read(Path("target")), "kept");
  ASSERT_EQ(::mkfifo(Path("fifo").c_str(), 0600), 0);
  EXPECT_FALSE(WriteFileAtomically(Path("fifo"), "x", &error));
  EXPECT_THAT(error, HasSubstr("is a FIFO"));
  EXPECT_TRUE(fs::is_fifo(Path("fifo")));
  EXPECT_FALSE(WriteFileAtomically("/dev/null", "x", &error));
  EXPECT_THAT(error, HasSubstr("is a character device"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(Entries(), 3u) << "no temporaries";
}

TEST_F(ResultFolderTest, CommitAllWritesEveryFileBeforeReplacingAny) {
  std::string error;
  Write(Path("a"), "old a");
  AtomicFileWriter a, b;
  ASSERT_TRUE(a.Open(Path("a"), &error)) << error;
  ASSERT_TRUE(b.Open(Path("b"), &error)) << error;
  a.stream() << "new a";
  b.stream() << "new b";
  // A FIFO put at b's place after Open: b's rename is refused, and a is not replaced either.
  ASSERT_EQ(::mkfifo(Path("b").c_str(), 0600), 0);
  EXPECT_FALSE(AtomicFileWriter::CommitAll({&a, &b}, &error));
  EXPECT_EQ(Read(Path("a")), "new a") << "renames are not undone; the writes were complete";
  EXPECT_TRUE(fs::is_fifo(Path("b")));
  EXPECT_EQ(Entries(), 2u) << "no temporaries";
}

TEST_F(ResultFolderTest, OutputsThatAreInputsAreFoundThroughLinksAndFolders) {
  Write(Path("in.csv"), "x");
  fs::create_hard_link(Path("in.csv"), Path("hard.csv"));
  EXPECT_THAT(CheckOutputsAreNotInputs({{"--out", Path("hard.csv")}}, {{"--logs", Path("in.csv")}}),
              HasSubstr("is the same file as --logs"));
  EXPECT_EQ(CheckOutputsAreNotInputs({{"--out", Path("new.csv")}}, {{"--logs", Path("in.csv")}}),
            "");
  fs::create_directories(Path("dir"));
  Write(Path("dir/world.yaml"), "w");
  EXPECT_THAT(
      CheckOutputsAreNotInputs({{"--out", Path("dir")}}, {{"--world", Path("dir/world.yaml")}}),
      HasSubstr("lies inside the output folder"));
}

TEST_F(ResultFolderTest, RegisteredTemporariesAreRemovedOnRequest) {
  fs::create_directories(Path("t/sub/deeper"));
  Write(Path("t/sub/deeper/f"), "1");
  Write(Path("t/g"), "2");
  Write(Path("file.tmp"), "3");
  ASSERT_TRUE(RegisterTemporary(Path("t")));
  ASSERT_TRUE(RegisterTemporary(Path("file.tmp")));
  RemoveRegisteredTemporaries();  // what the SIGTERM handler calls
  EXPECT_EQ(Entries(), 0u);
}

}  // namespace
}  // namespace riskplan
