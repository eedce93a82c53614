// The MovingAI loaders: the shipped files load with the geometry and cell counts the files
// themselves state, and every kind of malformed input (wrong header, wrong sizes, truncated
// file, bad characters, non-numbers, NaN, out-of-range coordinates) is an error that names the
// file and the line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "riskplan/core/io/map_file.h"
#include "riskplan/core/io/movingai.h"
#include "riskplan/core/memory_budget.h"

namespace riskplan {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kData = std::string(RISKPLAN_TEST_DATA_DIR) + "/movingai/";

class MovingAiFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("riskplan_io_movingai_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // Loads a 2-D map that must fail; returns the error.
  std::string MapError(const std::string& text) {
    const std::string path = Write("bad.map", text);
    VoxelGrid grid;
    std::string error;
    EXPECT_FALSE(LoadMovingAiMap(path, &grid, &error)) << text;
    EXPECT_THAT(error, StartsWith(path + ":")) << error;
    return error;
  }
  std::string Map3DError(const std::string& text) {
    const std::string path = Write("bad.3dmap", text);
    VoxelGrid grid;
    std::string error;
    EXPECT_FALSE(LoadMovingAi3DMap(path, &grid, &error)) << text;
    EXPECT_THAT(error, StartsWith(path + ":")) << error;
    return error;
  }
  std::string ScenError(const std::string& text) {
    const std::string path = Write("bad.scen", text);
    MovingAiScenarioFile scen;
    std::string error;
    EXPECT_FALSE(LoadMovingAiScenarios(path, &scen, &error)) << text;
    EXPECT_THAT(error, StartsWith(path + ":")) << error;
    return error;
  }
  // ":<line>: " as it appears after the path.
  static std::string Line(int n) {
    std::string s = ":";  // not ":" + to_string(n): GCC 12's -Wrestrict false positive (PR 105651)
    s += std::to_string(n);
    s += ": ";
    return s;
  }

  std::filesystem::path dir_;
};

// Found by the movingai_map fuzzer (fuzz/corpus/movingai_map/timeout-voxel-88M-cells): an 18-byte
// header that declares 11000002 x 1 x 8 = 88000016 cells. The check must come before the grid is
// allocated; 88000016 cells x kBytesPerMapCell (24 B) = 2.0 GiB against a 64 MiB budget.
TEST_F(MovingAiFiles, A3DMapBeyondTheMemoryBudgetIsRefusedBeforeAllocation) {
  const double saved = MemoryBudgetInBytes();
  SetMemoryBudgetInBytes(64.0 * 1024 * 1024);
  const std::string error = Map3DError("voxel 11000002 1 8");
  SetMemoryBudgetInBytes(saved);
  EXPECT_THAT(error, AllOf(HasSubstr(Line(1)), HasSubstr("88000016 cells needs 2.0 GiB"),
                           HasSubstr("more than the memory budget of 64 MiB")));
}

// --- 2-D maps ---------------------------------------------------------------------------------

TEST_F(MovingAiFiles, ArenaMapLoadsWithEveryCellKnownAndTheFilesPassableCount) {
  VoxelGrid grid;
  std::string error;
  ASSERT_TRUE(LoadMovingAiMap(kData + "2d/arena.map", &grid, &error)) << error;
  const GridGeometry& g = grid.geometry();
  EXPECT_EQ(g.nx(), 49);
  EXPECT_EQ(g.ny(), 49);
  EXPECT_EQ(g.nz(), 1);
  EXPECT_EQ(g.resolution(), 1.0);
  // Oracle: the passable characters of the file, counted independently of the loader.
  std::ifstream in(kData + "2d/arena.map");
  std::string line;
  for (int i = 0; i < 4; ++i) std::getline(in, line);
  int passable = 0;
  while (std::getline(in, line)) {
    for (char c : line) passable += c == '.' || c == 'G';
  }
  int free_cells = 0;
  for (CellId c = 0; c < g.NumCells(); ++c) {
    ASSERT_TRUE(grid.IsKnown(c));
    ASSERT_TRUE(grid.Occupancy(c) == 0.0f || grid.Occupancy(c) == 1.0f);
    free_cells += grid.Occupancy(c) == 0.0f;
  }
  EXPECT_EQ(free_cells, passable);
  EXPECT_EQ(free_cells, 2054);  // `tail -n +5 arena.map | fold -w1 | sort | uniq -c`
}

TEST_F(MovingAiFiles, MapRowIsYAndColumnIsX) {
  // Row 0 ".@G", row 1 "T.S": blocked cells (1,0), (0,1), (2,1).
  const std::string path = Write("tiny.map", "type octile\nheight 2\nwidth 3\nmap\n.@G\nT.S\n");
  VoxelGrid grid;
  std::string error;
  ASSERT_TRUE(LoadMovingAiMap(path, &grid, &error)) << error;
  const GridGeometry& g = grid.geometry();
  ASSERT_EQ(g.nx(), 3);
  ASSERT_EQ(g.ny(), 2);
  const float expected[2][3] = {{0, 1, 0}, {1, 0, 1}};
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      EXPECT_EQ(grid.Occupancy(g.Id(x, y, 0)), expected[y][x]) << x << "," << y;
}

TEST_F(MovingAiFiles, MapAcceptsWidthBeforeHeightAndWindowsLineEnds) {
  const std::string path = Write("crlf.map", "type octile\r\nwidth 2\r\nheight 1\r\nmap\r\n.@\r\n");
  VoxelGrid grid;
  std::string error;
  ASSERT_TRUE(LoadMovingAiMap(path, &grid, &error)) << error;
  EXPECT_EQ(grid.geometry().nx(), 2);
  EXPECT_EQ(grid.geometry().ny(), 1);
  EXPECT_TRUE(grid.IsOccupied(1));
}

TEST_F(MovingAiFiles, MapWithWrongTypeLineNamesLine1) {
  EXPECT_THAT(MapError("type tile\nheight 1\nwidth 1\nmap\n.\n"),
              AllOf(HasSubstr(Line(1)), HasSubstr("expected 'type octile'")));
}

TEST_F(MovingAiFiles, MapWithMissingWidthNamesTheLine) {
  EXPECT_THAT(MapError("type octile\nheight 1\nmap\n.\n"),
              AllOf(HasSubstr(Line(3)), HasSubstr("expected 'width W'")));
}

TEST_F(MovingAiFiles, MapWithNonNumericOrZeroSizeIsRejected) {
  EXPECT_THAT(MapError("type octile\nheight abc\nwidth 1\nmap\n.\n"),
              AllOf(HasSubstr(Line(2)), HasSubstr("'abc' is not an integer")));
  EXPECT_THAT(MapError("type octile\nheight 1\nwidth 0\nmap\n\n"),
              AllOf(HasSubstr(Line(3)), HasSubstr("width 0 must be > 0")));
  EXPECT_THAT(MapError("type octile\nheight 1.5\nwidth 1\nmap\n.\n"), HasSubstr(Line(2)));
}

TEST_F(MovingAiFiles, MapWithoutMapLineNamesTheLine) {
  EXPECT_THAT(MapError("type octile\nheight 1\nwidth 1\nmapp\n.\n"),
              AllOf(HasSubstr(Line(4)), HasSubstr("expected 'map'")));
}

TEST_F(MovingAiFiles, TruncatedMapNamesTheLineAfterTheLastAndCountsRows) {
  // 3 rows announced, 2 present: the file has 6 lines, the missing row would be line 7.
  EXPECT_THAT(MapError("type octile\nheight 3\nwidth 2\nmap\n..\n..\n"),
              AllOf(HasSubstr(Line(7)), HasSubstr("file ends after 2 of 3 map rows")));
  // Cut inside the header.
  EXPECT_THAT(MapError("type octile\nheight 3\n"),
              AllOf(HasSubstr(Line(3)), HasSubstr("file ends")));
  EXPECT_THAT(MapError(""), AllOf(HasSubstr(Line(1)), HasSubstr("empty file")));
}

TEST_F(MovingAiFiles, MapRowOfWrongWidthNamesItsLine) {
  EXPECT_THAT(MapError("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"),
              AllOf(HasSubstr(Line(6)), HasSubstr("map row 1 has 2 characters, expected width 3")));
  EXPECT_THAT(MapError("type octile\nheight 1\nwidth 3\nmap\n....\n"),
              AllOf(HasSubstr(Line(5)), HasSubstr("has 4 characters")));
}

TEST_F(MovingAiFiles, MapWithExtraRowsIsRejected) {
  EXPECT_THAT(MapError("type octile\nheight 1\nwidth 2\nmap\n..\n..\n"),
              AllOf(HasSubstr(Line(6)), HasSubstr("unexpected content after the 1 map rows")));
}

TEST_F(MovingAiFiles, MapWithBadCharacterNamesLineAndColumn) {
  EXPECT_THAT(MapError("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n"),
              AllOf(HasSubstr(Line(6)), HasSubstr("bad character 'x' at column 2")));
  EXPECT_THAT(MapError(std::string("type octile\nheight 1\nwidth 3\nmap\n.") + '\x01' + ".\n"),
              HasSubstr("bad character '\\x01'"));
  EXPECT_THAT(MapError("type octile\nheight 1\nwidth 3\nmap\n.\t.\n"), HasSubstr("'\\x09'"));
}

TEST_F(MovingAiFiles, MissingFileSaysCannotOpen) {
  VoxelGrid grid;
  std::string error;
  const std::string path = (dir_ / "no-such.map").string();
  EXPECT_FALSE(LoadMovingAiMap(path, &grid, &error));
  EXPECT_EQ(error, path + ": cannot open: No such file or directory");
  EXPECT_FALSE(LoadMovingAiMap(dir_.string(), &grid, &error));
  EXPECT_EQ(error, dir_.string() + ": cannot open: Is a directory");
}

// --- 3-D maps ---------------------------------------------------------------------------------

TEST_F(MovingAiFiles, Simple3DMapLoadsItsBlockedVoxels) {
  VoxelGrid grid;
  std::string error;
  ASSERT_TRUE(LoadMovingAi3DMap(kData + "3d/Simple.3dmap", &grid, &error)) << error;
  const GridGeometry& g = grid.geometry();
  EXPECT_EQ(g.nx(), 105);
  EXPECT_EQ(g.ny(), 132);
  EXPECT_EQ(g.nz(), 105);
  int blocked = 0;
  for (CellId c = 0; c < g.NumCells(); ++c) {
    ASSERT_TRUE(grid.IsKnown(c));
    blocked += grid.IsOccupied(c);
  }
  EXPECT_EQ(blocked, 512);                         // `tail -n +2 Simple.3dmap | sort -u | wc -l`
  EXPECT_TRUE(grid.IsOccupied(g.Id(50, 50, 50)));  // the file's first voxel
}

TEST_F(MovingAiFiles, Bad3DMapsNameFileAndLine) {
  EXPECT_THAT(Map3DError("voxels 2 2 2\n"),
              AllOf(HasSubstr(Line(1)), HasSubstr("expected 'voxel X Y Z'")));
  EXPECT_THAT(Map3DError("voxel 2 2\n"), HasSubstr(Line(1)));
  EXPECT_THAT(Map3DError("voxel 2 two 2\n"),
              AllOf(HasSubstr(Line(1)), HasSubstr("'two' is not an integer")));
  EXPECT_THAT(Map3DError("voxel 2 0 2\n"),
              AllOf(HasSubstr(Line(1)), HasSubstr("Y = 0 must be > 0")));
  EXPECT_THAT(Map3DError("voxel 2 2 2\n0 0 0\n1 1\n"),
              AllOf(HasSubstr(Line(3)), HasSubstr("expected a blocked voxel 'x y z'")));
  EXPECT_THAT(Map3DError("voxel 2 2 2\n0 0 nan\n"),
              AllOf(HasSubstr(Line(2)), HasSubstr("'nan' is not an integer")));
  EXPECT_THAT(Map3DError("voxel 2 2 2\n0 2 0\n"),
              AllOf(HasSubstr(Line(2)), HasSubstr("outside the map: y must be in [0, 2)")));
  EXPECT_THAT(Map3DError("voxel 2 2 2\n0 -1 0\n"), HasSubstr("outside the map"));
  EXPECT_THAT(Map3DError("voxel 5000 5000 5000\n"),
              AllOf(HasSubstr(Line(1)), HasSubstr("2^31 - 1")));
  EXPECT_THAT(Map3DError(""), HasSubstr("empty file"));
}

// --- scenarios --------------------------------------------------------------------------------

TEST_F(MovingAiFiles, ArenaScenariosLoadInFileOrderWithLinesAndPrintedTolerance) {
  MovingAiScenarioFile scen;
  std::string error;
  ASSERT_TRUE(LoadMovingAiScenarios(kData + "2d/arena.map.scen", &scen, &error)) << error;
  EXPECT_EQ(scen.dimensions, 2);
  EXPECT_EQ(scen.map_name, "maps/dao/arena.map");
  ASSERT_EQ(scen.scenarios.size(), 160u);  // 161 lines minus "version 1"
  const MovingAiScenario& s = scen.scenarios[0];
  EXPECT_EQ(s.line, 2);
  EXPECT_EQ(s.bucket, 0);
  EXPECT_EQ(s.map_width, 49);
  EXPECT_EQ(s.map_height, 49);
  EXPECT_EQ(s.start, (Cell{1, 11, 0}));
  EXPECT_EQ(s.goal, (Cell{1, 12, 0}));
  EXPECT_EQ(s.optimal, 1.0);
  // %g with 6 significant digits: "1" is 1.00000 +- 5e-6, plus the generator's float sqrt(2)
  // error for at most 1 / sqrt(2) diagonal moves.
  const double sqrt2 = std::sqrt(2.0);
  EXPECT_DOUBLE_EQ(s.optimal_tolerance, 5e-6 + (sqrt2 - static_cast<float>(sqrt2)) / sqrt2);
  EXPECT_EQ(scen.scenarios.back().line, 161);
  for (const MovingAiScenario& t : scen.scenarios) {
    // Half a unit of the 6th significant digit: between 5e-7 (9.99999) and 5e-6 (1.00000)
    // relative, e.g. 62.1543 +- 5e-5; the float sqrt(2) term adds 1.7e-8 relative.
    EXPECT_LE(t.optimal_tolerance, 5.02e-6 * t.optimal);
    EXPECT_GE(t.optimal_tolerance, 5e-7 * t.optimal);
  }
}

TEST_F(MovingAiFiles, TwoDOptimaWerePricedWithAFloatSqrt2AndTheToleranceCoversIt) {
  // lak303d.map.scen line 589: (100, 169) -> (91, 114), published 235.764. Every optimal path has
  // 100 straight and 96 diagonal moves (A* path, and 235.7645 - 96 sqrt 2 is the integer 100).
  MovingAiScenarioFile scen;
  std::string error;
  ASSERT_TRUE(LoadMovingAiScenarios(kData + "2d/lak303d.map.scen", &scen, &error)) << error;
  const MovingAiScenario& s = scen.scenarios[587];
  ASSERT_EQ(s.line, 589);
  ASSERT_EQ(s.optimal, 235.764);
  const double exact = 100 + 96 * std::sqrt(2.0);
  const double with_float_sqrt2 =
      100 + 96 * static_cast<double>(static_cast<float>(std::sqrt(2.0)));
  char printed_exact[32], printed_float[32];
  std::snprintf(printed_exact, sizeof printed_exact, "%.6g", exact);
  std::snprintf(printed_float, sizeof printed_float, "%.6g", with_float_sqrt2);
  EXPECT_STREQ(printed_exact, "235.765");  // the exact cost would have been printed so
  EXPECT_STREQ(printed_float, "235.764");  // the generator's float sqrt(2) gives the file's text
  EXPECT_GT(std::abs(exact - s.optimal), 5e-4);  // beyond half a unit of the printed digit
  EXPECT_LE(std::abs(exact - s.optimal), s.optimal_tolerance);
}

TEST_F(MovingAiFiles, Simple3DScenariosUseTheFixedEightDecimals) {
  MovingAiScenarioFile scen;
  std::string error;
  ASSERT_TRUE(LoadMovingAiScenarios(kData + "3d/Simple.3dmap.3dscen", &scen, &error)) << error;
  EXPECT_EQ(scen.dimensions, 3);
  EXPECT_EQ(scen.map_name, "Simple.3dmap");
  ASSERT_EQ(scen.scenarios.size(), 10000u);
  const MovingAiScenario& s = scen.scenarios[0];  // "56 76 52 48 85 45 15.31710829 1.054"
  EXPECT_EQ(s.line, 3);
  EXPECT_EQ(s.start, (Cell{56, 76, 52}));
  EXPECT_EQ(s.goal, (Cell{48, 85, 45}));
  EXPECT_DOUBLE_EQ(s.optimal, 15.31710829);
  EXPECT_DOUBLE_EQ(s.ratio, 1.054);
  EXPECT_DOUBLE_EQ(s.optimal_tolerance, 0.5e-8);
}

TEST_F(MovingAiFiles, BadScenarioHeadersNameLine1) {
  EXPECT_THAT(ScenError("versoin 1\n"),
              AllOf(HasSubstr(Line(1)), HasSubstr("expected 'version 1'")));
  EXPECT_THAT(ScenError("version 2\n"),
              AllOf(HasSubstr(Line(1)), HasSubstr("unsupported scenario version")));
  EXPECT_THAT(ScenError(""), AllOf(HasSubstr(Line(1)), HasSubstr("empty file")));
}

TEST_F(MovingAiFiles, Bad2DScenarioLinesNameTheirLine) {
  const std::string ok = "0\tm.map\t4\t4\t0\t0\t3\t3\t4.24264\n";
  EXPECT_THAT(ScenError("version 1\n" + ok + "0\tm.map\t4\t4\t0\t0\t3\t3\n"),
              AllOf(HasSubstr(Line(3)), HasSubstr("expected 9 tab-separated fields"),
                    HasSubstr("found 8")));
  EXPECT_THAT(ScenError("version 1\n" + ok + "0\tm.map\t4\t4\t0\t0\t3\tthree\t1\n"),
              AllOf(HasSubstr(Line(3)), HasSubstr("goal y 'three' is not an integer")));
  EXPECT_THAT(ScenError("version 1\n0\tm.map\t4\t4\t0\t0\t3\t3\tnan\n"),
              AllOf(HasSubstr(Line(2)), HasSubstr("optimal cost 'nan' must be finite")));
  EXPECT_THAT(ScenError("version 1\n0\tm.map\t4\t4\t0\t0\t3\t3\t4.2x\n"),
              HasSubstr("optimal cost '4.2x' is not a number"));
  EXPECT_THAT(ScenError("version 1\n0\tm.map\t4\t4\t0\t-1\t3\t3\t4\n"),
              AllOf(HasSubstr(Line(2)), HasSubstr("start y -1 is negative")));
  EXPECT_THAT(ScenError("version 1\n0\tm.map\t4\t4\t0\t0\t4\t3\t4\n"),
              AllOf(HasSubstr(Line(2)), HasSubstr("goal (4, 3) is outside the 4 x 4 map")));
  EXPECT_THAT(ScenError("version 1\n0\tm.map\t0\t4\t0\t0\t1\t1\t1\n"), HasSubstr("map width '0'"));
  // A file cut in the middle of its last line.
  EXPECT_THAT(ScenError("version 1\n" + ok + "0\tm.map\t4\t4\t0"),
              AllOf(HasSubstr(Line(3)), HasSubstr("found 5")));
}

TEST_F(MovingAiFiles, Bad3DScenarioLinesNameTheirLine) {
  EXPECT_THAT(ScenError("version 1\nm.3dmap\n1 2 3 4 5 6 7.5\n"),
              AllOf(HasSubstr(Line(3)), HasSubstr("expected 8 fields"), HasSubstr("found 7")));
  EXPECT_THAT(ScenError("version 1\nm.3dmap\n1 2 3 4 5 6 7.5 1.0\n1 2 3 4 5 x 7.5 1.0\n"),
              AllOf(HasSubstr(Line(4)), HasSubstr("goal z 'x' is not an integer")));
  EXPECT_THAT(ScenError("version 1\nm.3dmap\n1 2 3 4 5 6 inf 1.0\n"), HasSubstr("must be finite"));
  EXPECT_THAT(ScenError("version 1\nm.3dmap\n1 2 3 4 5 6 -2 1.0\n"), HasSubstr(">= 0"));
}

TEST_F(MovingAiFiles, ScenariosThatDoNotFitTheMapNameTheScenarioLine) {
  MovingAiScenarioFile scen;
  std::string error;
  const std::string scen_path = kData + "2d/arena.map.scen";
  ASSERT_TRUE(LoadMovingAiScenarios(scen_path, &scen, &error)) << error;
  EXPECT_FALSE(CheckScenariosFitMap(scen, scen_path, GridGeometry(10, 10, 1, 1.0), &error));
  EXPECT_EQ(error, scen_path + ":2: the scenario is for a 49 x 49 map, but the map is 10 x 10");
  EXPECT_TRUE(CheckScenariosFitMap(scen, scen_path, GridGeometry(49, 49, 1, 1.0), &error));

  const std::string p3 =
      Write("s.3dscen", "version 1\nm.3dmap\n1 1 1 2 2 2 1.7 1\n1 1 1 2 9 2 8 1\n");
  ASSERT_TRUE(LoadMovingAiScenarios(p3, &scen, &error)) << error;
  EXPECT_FALSE(CheckScenariosFitMap(scen, p3, GridGeometry(4, 4, 4, 1.0), &error));
  EXPECT_EQ(error, p3 + ":4: goal (2, 9, 2) is outside the 4 x 4 x 4 map");
}

// --- format detection -------------------------------------------------------------------------

TEST_F(MovingAiFiles, LoadMapRecognisesTheFormatByContentNotName) {
  VoxelGrid grid;
  MapFormat format;
  std::string error;
  ASSERT_TRUE(LoadMap(kData + "2d/arena.map", &grid, &format, &error)) << error;
  EXPECT_EQ(format, MapFormat::kMovingAi2D);
  const std::string renamed = Write("renamed.txt", "voxel 2 3 4\n1 1 1\n");
  ASSERT_TRUE(LoadMap(renamed, &grid, &format, &error)) << error;
  EXPECT_EQ(format, MapFormat::kMovingAi3D);
  EXPECT_EQ(grid.geometry().nz(), 4);

  const std::string junk = Write("junk.map", "hello\n");
  EXPECT_FALSE(LoadMap(junk, &grid, &format, &error));
  EXPECT_THAT(error, AllOf(StartsWith(junk + ":1: not a map file"), HasSubstr("'hello'")));
}

}  // namespace
}  // namespace riskplan
