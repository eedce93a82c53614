// The riskplan voxel map format (core/io/voxel_map_file.h) and the atomic writer: Save then
// Load reproduces a grid bit-exactly, malformed files are errors naming file and line, and a
// failed save leaves neither a partial file nor a temporary behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "riskplan/core/io/atomic_file.h"
#include "riskplan/core/io/map_file.h"
#include "riskplan/core/io/voxel_map_file.h"
#include "tests/support/random_maps.h"

namespace riskplan {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

class VoxelMapFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("riskplan_io_voxmap_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(Path(name), std::ios::binary) << text;
    return Path(name);
  }
  static std::string Read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // Names of the files in the test's directory.
  std::vector<std::string> Files() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(dir_))
      out.push_back(e.path().filename());
    std::sort(out.begin(), out.end());
    return out;
  }
  std::string Error(const std::string& text) {
    const std::string path = Write("bad.voxmap", text);
    VoxelGrid grid;
    std::string error;
    EXPECT_FALSE(LoadVoxelMap(path, &grid, &error)) << text;
    EXPECT_THAT(error, StartsWith(path + ":")) << error;
    return error;
  }
  static std::string Line(int n) {
    std::string s = ":";  // not ":" + to_string(n): GCC 12's -Wrestrict false positive (PR 105651)
    s += std::to_string(n);
    s += ": ";
    return s;
  }
  static std::string Header(const std::string& rest = "") {
    return "riskplan-voxmap 1\nsize 2 2 1\nresolution 0.5\norigin 0 0 0\ndefault 0\ncells\n" + rest;
  }

  std::filesystem::path dir_;
};

VoxelGrid RandomGridWithGeometry(std::uint64_t seed, double unknown_fraction) {
  testing::RandomMapOptions o;
  o.nx = 7;
  o.ny = 5;
  o.nz = 3;
  o.blocked_fraction = 0.2;
  o.max_free_occupancy = 0.37;
  o.unknown_fraction = unknown_fraction;
  const VoxelGrid random = testing::RandomGrid(o, seed);
  // Same cells on a grid with a non-trivial origin and resolution.
  VoxelGrid grid(GridGeometry(7, 5, 3, 0.1 + 0.2 * seed, Point3{-12.25, 1.0 / 3.0, 1e-7}));
  for (CellId c = 0; c < grid.geometry().NumCells(); ++c) {
    if (random.IsKnown(c)) {
      grid.SetKnown(c, random.Occupancy(c));
    } else {
      grid.SetUnknown(c);
    }
  }
  return grid;
}

TEST_F(VoxelMapFile, SaveThenLoadReproducesTheGridExactly) {
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    // Mostly known (default = a known value) and mostly unknown (default unknown).
    for (double unknown : {0.05, 0.9}) {
      const VoxelGrid grid = RandomGridWithGeometry(seed, unknown);
      const std::string path = Path("g.voxmap");
      std::string error;
      ASSERT_TRUE(SaveVoxelMap(grid, path, &error)) << error;
      VoxelGrid back;
      ASSERT_TRUE(LoadVoxelMap(path, &back, &error)) << error;
      EXPECT_TRUE(back == grid) << "seed " << seed << " unknown " << unknown;
      EXPECT_EQ(back.geometry(), grid.geometry());
    }
  }
}

TEST_F(VoxelMapFile, WriterListsOnlyCellsThatDifferFromTheDefault) {
  VoxelGrid grid(GridGeometry(3, 3, 2, 1.0));
  grid.FillKnown(0.0f);
  grid.SetKnown(grid.geometry().Id(1, 2, 1), 1.0f);
  grid.SetUnknown(grid.geometry().Id(0, 0, 0));
  const std::string path = Path("sparse.voxmap");
  std::string error;
  ASSERT_TRUE(SaveVoxelMap(grid, path, &error)) << error;
  EXPECT_EQ(Read(path),
            "riskplan-voxmap 1\nsize 3 3 2\nresolution 1\norigin 0 0 0\ndefault 0\ncells\n"
            "0 0 0 unknown\n1 2 1 1\n");
  EXPECT_EQ(Files(), std::vector<std::string>{"sparse.voxmap"});  // no temporary left
}

TEST_F(VoxelMapFile, ReaderSkipsCommentsAndBlankLines) {
  const std::string path = Write("c.voxmap",
                                 "riskplan-voxmap 1\n# a comment\n\nsize 2 1 1\n  # indented\n"
                                 "resolution 0.25\norigin 1 2 3\ndefault unknown\ncells\n"
                                 "\n1 0 0 0.75\n# end\n");
  VoxelGrid grid;
  std::string error;
  ASSERT_TRUE(LoadVoxelMap(path, &grid, &error)) << error;
  EXPECT_EQ(grid.geometry(), GridGeometry(2, 1, 1, 0.25, Point3{1, 2, 3}));
  EXPECT_FALSE(grid.IsKnown(0));
  EXPECT_TRUE(grid.IsKnown(1));
  EXPECT_EQ(grid.Occupancy(1), 0.75f);
  // Below the float range: rounds to 0 instead of failing (or leaving garbage).
  const std::string tiny = Write("tiny.voxmap", Header("1 1 0 1e-50\n"));
  ASSERT_TRUE(LoadVoxelMap(tiny, &grid, &error)) << error;
  EXPECT_EQ(grid.Occupancy(grid.geometry().Id(1, 1, 0)), 0.0f);
  EXPECT_TRUE(grid.IsKnown(grid.geometry().Id(1, 1, 0)));
  MapFormat format;
  ASSERT_TRUE(LoadMap(path, &grid, &format, &error)) << error;
  EXPECT_EQ(format, MapFormat::kVoxelMap);
}

TEST_F(VoxelMapFile, WrongHeadersNameTheirLine) {
  EXPECT_THAT(Error("riskplan-voxels 1\n"),
              AllOf(HasSubstr(Line(1)), HasSubstr("expected 'riskplan-voxmap 1'")));
  EXPECT_THAT(Error("riskplan-voxmap 2\n"),
              AllOf(HasSubstr(Line(1)), HasSubstr("unsupported format version")));
  EXPECT_THAT(Error("riskplan-voxmap 1\nsize 2 2\n"),
              AllOf(HasSubstr(Line(2)), HasSubstr("expected 'size NX NY NZ'")));
  EXPECT_THAT(Error("riskplan-voxmap 1\nresolution 1\n"),
              AllOf(HasSubstr(Line(2)), HasSubstr("size")));
  EXPECT_THAT(Error("riskplan-voxmap 1\nsize 2 2 1\norigin 0 0 0\n"),
              AllOf(HasSubstr(Line(3)), HasSubstr("expected 'resolution R'")));
  EXPECT_THAT(Error("riskplan-voxmap 1\nsize 2 2 1\nresolution 1\norigin 0 0 0\ndefault 0\n"),
              AllOf(HasSubstr(Line(6)), HasSubstr("file ends in the header; expected 'cells'")));
  EXPECT_THAT(Error(""), AllOf(HasSubstr(Line(1)), HasSubstr("empty file")));
}

TEST_F(VoxelMapFile, BadSizesAndNumbersAreRejected) {
  EXPECT_THAT(Error("riskplan-voxmap 1\nsize 2 x 1\n"),
              AllOf(HasSubstr(Line(2)), HasSubstr("NY 'x' is not an integer")));
  EXPECT_THAT(Error("riskplan-voxmap 1\nsize 2 2 0\n"),
              AllOf(HasSubstr(Line(2)), HasSubstr("NZ = 0 must be > 0")));
  EXPECT_THAT(Error("riskplan-voxmap 1\nsize 2000 2000 2000\n"), HasSubstr("2^31 - 1"));
  EXPECT_THAT(Error("riskplan-voxmap 1\nsize 2 2 1\nresolution 0\n"),
              AllOf(HasSubstr(Line(3)), HasSubstr("resolution '0' must be > 0")));
  EXPECT_THAT(Error("riskplan-voxmap 1\nsize 2 2 1\nresolution nan\n"),
              HasSubstr("'nan' must be finite"));
  EXPECT_THAT(Error("riskplan-voxmap 1\nsize 2 2 1\nresolution 1\norigin 0 inf 0\n"),
              AllOf(HasSubstr(Line(4)), HasSubstr("origin y 'inf' must be finite")));
  EXPECT_THAT(Error("riskplan-voxmap 1\nsize 2 2 1\nresolution 1\norigin 0 0 0\ndefault 1.5\n"),
              AllOf(HasSubstr(Line(5)), HasSubstr("not a probability in [0, 1]")));
}

TEST_F(VoxelMapFile, BadCellLinesNameTheirLine) {
  EXPECT_THAT(Error(Header("0 0 0 0.5\n1 1 0\n")),
              AllOf(HasSubstr(Line(8)), HasSubstr("expected a cell 'x y z P' or 'x y z unknown'")));
  EXPECT_THAT(Error(Header("0 2 0 0.5\n")),
              AllOf(HasSubstr(Line(7)), HasSubstr("outside the map: y must be in [0, 2)")));
  EXPECT_THAT(Error(Header("0 0 -1 0.5\n")), HasSubstr("outside the map: z"));
  EXPECT_THAT(Error(Header("0 a 0 0.5\n")), HasSubstr("cell y 'a' is not an integer"));
  EXPECT_THAT(Error(Header("1 1 0 nan\n")),
              AllOf(HasSubstr(Line(7)), HasSubstr("occupancy 'nan' must be finite")));
  EXPECT_THAT(Error(Header("1 1 0 -0.1\n")), HasSubstr("not a probability"));
  EXPECT_THAT(Error(Header("1 1 0 free\n")), HasSubstr("occupancy 'free' is not a number"));
  EXPECT_THAT(Error(Header("1 1 0 0.5\n0 0 0 1\n1 1 0 unknown\n")),
              AllOf(HasSubstr(Line(9)), HasSubstr("cell (1, 1, 0) is listed twice")));
}

TEST_F(VoxelMapFile, FailedSaveKeepsTheOldFileAndLeavesNoTemporary) {
  const std::string path = Write("keep.voxmap", "old contents\n");
  VoxelGrid grid(GridGeometry(2, 2, 2, 1.0));
  grid.SetKnown(3, std::numeric_limits<float>::quiet_NaN());
  std::string error;
  EXPECT_FALSE(SaveVoxelMap(grid, path, &error));
  EXPECT_THAT(error, AllOf(StartsWith(path + ": cell (1, 1, 0)"), HasSubstr("not saved")));
  EXPECT_EQ(Read(path), "old contents\n");
  EXPECT_EQ(Files(), std::vector<std::string>{"keep.voxmap"});

  const std::string nowhere = Path("no-such-dir/x.voxmap");
  EXPECT_FALSE(SaveVoxelMap(VoxelGrid(GridGeometry(1, 1, 1, 1.0)), nowhere, &error));
  EXPECT_THAT(error, AllOf(StartsWith(nowhere + ": cannot create"),
                           HasSubstr("No such file or directory")));
}

TEST_F(VoxelMapFile, AtomicWriterShowsNothingUntilCommit) {
  const std::string path = Path("out.csv");
  std::string error;
  {
    AtomicFileWriter w;
    ASSERT_TRUE(w.Open(path, &error)) << error;
    w.stream() << "partial";
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_TRUE(std::filesystem::exists(w.temp_path()));
  }  // destroyed without Commit: abandoned
  EXPECT_TRUE(Files().empty());
  AtomicFileWriter w;
  ASSERT_TRUE(w.Open(path, &error)) << error;
  w.stream() << "a,b\n1,2\n";
  ASSERT_TRUE(w.Commit(&error)) << error;
  EXPECT_EQ(Read(path), "a,b\n1,2\n");
  EXPECT_EQ(Files(), std::vector<std::string>{"out.csv"});
}

}  // namespace
}  // namespace riskplan
