// .bt / .ot reading and writing: round trips, compatibility with OctoMap's own reader and writer
// (what octovis uses), and clear errors for unreadable, truncated or corrupt files.
#include "riskplan/maps/octree_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

namespace riskplan::maps {
namespace {

namespace fs = std::filesystem;

// A tree with random probabilities, a pruned uniform block and free and occupied voxels.
octomap::OcTree RandomTree(std::uint64_t seed) {
  octomap::OcTree t(0.2);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-3.0f, 3.0f), p(0.05f, 0.95f);
  for (int i = 0; i < 400; ++i) t.setNodeValue(u(rng), u(rng), u(rng), octomap::logodds(p(rng)));
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) t.updateNode(4.1 + 0.2 * i, 4.1 + 0.2 * j, 4.1 + 0.2 * k, true);
  return t;
}

std::string ReadBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
void WriteBytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

class OcTreeFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::path(::testing::TempDir()) /
        ("riskplan_octree_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // Nothing but `keep` in the folder (no temporaries left behind).
  void ExpectOnly(const std::vector<std::string>& keep) const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, keep);
  }
  fs::path dir_;
};

TEST_F(OcTreeFiles, FullFormatRoundTripsEveryNodeValue) {
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const octomap::OcTree tree = RandomTree(seed);
    std::string error;
    ASSERT_TRUE(WriteOcTree(tree, Path("a.ot"), &error)) << error;
    const auto back = ReadOcTree(Path("a.ot"), SensorModelOptions{}, &error);
    ASSERT_NE(back, nullptr) << error;
    EXPECT_TRUE(*back == tree);
    EXPECT_EQ(back->getResolution(), 0.2);
  }
}

TEST_F(OcTreeFiles, BinaryFormatRoundTripsTheMaximumLikelihoodTree) {
  const octomap::OcTree tree = RandomTree(7);
  std::string error;
  ASSERT_TRUE(WriteOcTree(tree, Path("a.bt"), &error)) << error;
  const auto back = ReadOcTree(Path("a.bt"), SensorModelOptions{}, &error);
  ASSERT_NE(back, nullptr) << error;
  octomap::OcTree expected(tree);
  expected.toMaxLikelihood();
  expected.prune();
  EXPECT_TRUE(*back == expected);
  // The written tree itself is untouched.
  EXPECT_EQ(tree.size(), RandomTree(7).size());
}

TEST_F(OcTreeFiles, BinaryLeavesTakeTheReadersClampingValues) {
  octomap::OcTree tree(0.5);
  tree.updateNode(0.1, 0.1, 0.1, true);
  tree.updateNode(1.1, 0.1, 0.1, false);
  std::string error;
  ASSERT_TRUE(WriteOcTree(tree, Path("a.bt"), &error)) << error;
  const auto back = ReadOcTree(Path("a.bt"), SensorModelOptions::GroundTruth(), &error);
  ASSERT_NE(back, nullptr) << error;
  EXPECT_NEAR(back->search(0.1, 0.1, 0.1)->getOccupancy(), 0.999, 1e-6);
  EXPECT_NEAR(back->search(1.1, 0.1, 0.1)->getOccupancy(), 0.001, 1e-6);
}

TEST_F(OcTreeFiles, OctoMapReadsOurFilesAndWeReadOctoMaps) {
  octomap::OcTree tree = RandomTree(3);
  std::string error;
  ASSERT_TRUE(WriteOcTree(tree, Path("ours.ot"), &error)) << error;
  ASSERT_TRUE(WriteOcTree(tree, Path("ours.bt"), &error)) << error;
  std::unique_ptr<octomap::AbstractOcTree> theirs(octomap::AbstractOcTree::read(Path("ours.ot")));
  ASSERT_NE(theirs, nullptr);
  EXPECT_TRUE(*dynamic_cast<octomap::OcTree*>(theirs.get()) == tree);
  octomap::OcTree binary(0.1);
  ASSERT_TRUE(binary.readBinary(Path("ours.bt")));
  EXPECT_EQ(binary.getResolution(), 0.2);

  ASSERT_TRUE(tree.write(Path("theirs.ot")));
  const auto ot = ReadOcTree(Path("theirs.ot"), SensorModelOptions{}, &error);
  ASSERT_NE(ot, nullptr) << error;
  EXPECT_TRUE(*ot == tree);
  ASSERT_TRUE(tree.writeBinary(Path("theirs.bt")));  // converts `tree` to max likelihood
  const auto bt = ReadOcTree(Path("theirs.bt"), SensorModelOptions{}, &error);
  ASSERT_NE(bt, nullptr) << error;
  EXPECT_TRUE(*bt == tree);
}

TEST_F(OcTreeFiles, EmptyTreeRoundTrips) {
  octomap::OcTree empty(0.1);
  std::string error;
  for (const char* name : {"e.bt", "e.ot"}) {
    ASSERT_TRUE(WriteOcTree(empty, Path(name), &error)) << error;
    const auto back = ReadOcTree(Path(name), SensorModelOptions{}, &error);
    ASSERT_NE(back, nullptr) << name << ": " << error;
    EXPECT_EQ(back->size(), 0u);
  }
}

TEST_F(OcTreeFiles, MissingFileNamesTheFile) {
  std::string error;
  EXPECT_EQ(ReadOcTree(Path("nope.bt"), SensorModelOptions{}, &error), nullptr);
  EXPECT_NE(error.find("nope.bt: cannot open"), std::string::npos) << error;
}

TEST_F(OcTreeFiles, NotAnOctoMapFileNamesFileAndLine) {
  WriteBytes(Path("x.bt"), "hello\nworld\n");
  std::string error;
  EXPECT_EQ(ReadOcTree(Path("x.bt"), SensorModelOptions{}, &error), nullptr);
  EXPECT_NE(error.find("x.bt:1: not an OctoMap file"), std::string::npos) << error;
}

TEST_F(OcTreeFiles, BadHeaderValuesNameTheLine) {
  std::string error;
  WriteBytes(Path("r.ot"), "# Octomap OcTree file\n# comment\nid OcTree\nsize 1\nres -0.1\ndata\n");
  EXPECT_EQ(ReadOcTree(Path("r.ot"), SensorModelOptions{}, &error), nullptr);
  EXPECT_NE(error.find("r.ot:5: res '-0.1'"), std::string::npos) << error;
  WriteBytes(Path("s.ot"), "# Octomap OcTree file\nid OcTree\nsize many\nres 0.1\ndata\n");
  EXPECT_EQ(ReadOcTree(Path("s.ot"), SensorModelOptions{}, &error), nullptr);
  EXPECT_NE(error.find("s.ot:3: size 'many'"), std::string::npos) << error;
  WriteBytes(Path("c.ot"), "# Octomap OcTree file\nid ColorOcTree\nsize 0\nres 0.1\ndata\n");
  EXPECT_EQ(ReadOcTree(Path("c.ot"), SensorModelOptions{}, &error), nullptr);
  EXPECT_NE(error.find("'ColorOcTree' is not supported"), std::string::npos) << error;
}

// Every cut of a valid file, in the header or in the data, is an error naming the file.
TEST_F(OcTreeFiles, EveryTruncationIsAnErrorNamingTheFile) {
  const octomap::OcTree tree = RandomTree(11);
  for (const char* name : {"t.bt", "t.ot"}) {
    std::string error;
    ASSERT_TRUE(WriteOcTree(tree, Path(name), &error)) << error;
    const std::string bytes = ReadBytes(Path(name));
    const std::string cut_path = Path(std::string("cut_") + name);
    std::mt19937_64 rng(5);
    std::vector<std::size_t> cuts;
    for (std::size_t n = 0; n < 120 && n < bytes.size(); ++n) cuts.push_back(n);  // the header
    for (int i = 0; i < 200; ++i) cuts.push_back(rng() % bytes.size());
    cuts.push_back(bytes.size() - 1);
    for (std::size_t n : cuts) {
      WriteBytes(cut_path, bytes.substr(0, n));
      error.clear();
      EXPECT_EQ(ReadOcTree(cut_path, SensorModelOptions{}, &error), nullptr)
          << name << " cut at " << n;
      EXPECT_EQ(error.rfind(cut_path, 0), 0u) << error;
    }
  }
}

TEST_F(OcTreeFiles, TrailingBytesAndSizeMismatchAreErrors) {
  const octomap::OcTree tree = RandomTree(2);
  std::string error;
  ASSERT_TRUE(WriteOcTree(tree, Path("a.ot"), &error)) << error;
  WriteBytes(Path("b.ot"), ReadBytes(Path("a.ot")) + "xyz");
  EXPECT_EQ(ReadOcTree(Path("b.ot"), SensorModelOptions{}, &error), nullptr);
  EXPECT_NE(error.find("3 unexpected bytes"), std::string::npos) << error;
  std::string bytes = ReadBytes(Path("a.ot"));
  const std::size_t at = bytes.find("size ");
  bytes.replace(at, bytes.find('\n', at) - at, "size 3");
  WriteBytes(Path("c.ot"), bytes);
  EXPECT_EQ(ReadOcTree(Path("c.ot"), SensorModelOptions{}, &error), nullptr);
  EXPECT_NE(error.find("header's size 3 does not match"), std::string::npos) << error;
}

TEST_F(OcTreeFiles, WriteFailuresLeaveNothingBehind) {
  const octomap::OcTree tree = RandomTree(1);
  std::string error;
  EXPECT_FALSE(WriteOcTree(tree, Path("a.png"), &error));
  EXPECT_NE(error.find("unknown map file extension"), std::string::npos) << error;
  EXPECT_FALSE(WriteOcTree(tree, Path("no/such/dir/a.bt"), &error));
  EXPECT_NE(error.find("no/such/dir/a.bt"), std::string::npos) << error;
  ExpectOnly({});
  ASSERT_TRUE(WriteOcTree(tree, Path("a.bt"), &error)) << error;
  ExpectOnly({"a.bt"});
}

}  // namespace
}  // namespace riskplan::maps
