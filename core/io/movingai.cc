#include "riskplan/core/io/movingai.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>

#include "riskplan/core/io/internal/text_file.h"
#include "riskplan/core/memory_budget.h"

namespace riskplan {
namespace {

using internal::ParseDouble;
using internal::ParseInt;
using internal::Quote;
using internal::SplitBlanks;
using internal::TextFile;

constexpr std::int64_t kMaxCells = std::numeric_limits<VertexId>::max();

std::string Join(const std::vector<std::string_view>& fields) {
  std::string out;
  for (std::string_view f : fields) {
    if (!out.empty()) out += ' ';
    out += std::string(f);
  }
  return out;
}

// "<what> <token>" with token a positive int, e.g. "height 49".
bool ParseSizeLine(const TextFile& file, std::string_view line, std::string_view key, int* value,
                   std::string* error) {
  const auto f = SplitBlanks(line);
  if (f.size() != 2 || f[0] != key) {
    return file.Fail(error, "expected '" + std::string(key) + " <cells>', found " + Quote(line));
  }
  if (!ParseInt(f[1], value)) {
    return file.Fail(error, std::string(key) + " " + Quote(f[1]) + " is not an integer");
  }
  if (*value <= 0) {
    return file.Fail(error, std::string(key) + " " + std::to_string(*value) + " must be > 0");
  }
  return true;
}

bool CheckCellCount(const TextFile& file, std::int64_t cells, std::string* error) {
  if (cells > kMaxCells) {
    return file.Fail(error, "the map has " + std::to_string(cells) +
                                " cells, more than the 2^31 - 1 a graph can index");
  }
  const std::string over = CheckMemoryBudget(static_cast<double>(cells) * kBytesPerMapCell,
                                             "a map of " + std::to_string(cells) + " cells");
  if (!over.empty()) return file.Fail(error, over);
  return true;
}

// 0 = passable, 1 = blocked, -1 = not a MovingAI terrain character.
int Terrain(char c) {
  switch (c) {
    case '.':
    case 'G':
      return 0;
    case '@':
    case 'O':
    case 'T':
    case 'S':
    case 'W':
      return 1;
    default:
      return -1;
  }
}

bool ParseCoordinate(const TextFile& file, std::string_view token, const char* what, int* value,
                     std::string* error) {
  if (!ParseInt(token, value)) {
    return file.Fail(error, std::string(what) + " " + Quote(token) + " is not an integer");
  }
  if (*value < 0) {
    return file.Fail(error, std::string(what) + " " + std::to_string(*value) + " is negative");
  }
  return true;
}

bool ParseCost(const TextFile& file, std::string_view token, const char* what, double* value,
               std::string* error) {
  if (!ParseDouble(token, value)) {
    return file.Fail(error, std::string(what) + " " + Quote(token) + " is not a number");
  }
  if (!std::isfinite(*value) || *value < 0.0) {
    return file.Fail(error, std::string(what) + " " + Quote(token) + " must be finite and >= 0");
  }
  return true;
}

// How an optimal cost was printed: digits after the point, significant digits, exponent.
struct PrintedNumber {
  int decimals = 0;
  int significant = 0;
  bool exponent = false;
};

PrintedNumber Printed(std::string_view token) {
  PrintedNumber p;
  bool after_point = false, leading = true;
  for (char c : token) {
    if (c == 'e' || c == 'E') {
      p.exponent = true;
      break;
    }
    if (c == '.') {
      after_point = true;
      continue;
    }
    if (c < '0' || c > '9') continue;
    if (after_point) ++p.decimals;
    if (c != '0') leading = false;
    if (!leading) ++p.significant;
  }
  return p;
}

// Sets optimal_tolerance for every scenario (see LoadMovingAiScenarios in the header).
void SetTolerances(const std::vector<PrintedNumber>& printed, MovingAiScenarioFile* out) {
  if (printed.empty()) return;
  bool fixed = printed.front().decimals > 0;
  int max_significant = 1;
  for (const PrintedNumber& p : printed) {
    if (p.exponent || p.decimals != printed.front().decimals) fixed = false;
    max_significant = std::max(max_significant, p.significant);
  }
  // The 2-D optima were computed with sqrt(2) rounded to a float, 2.42e-8 below sqrt(2): a path
  // of b diagonal moves is published up to b * 2.42e-8 low, and b <= optimal / sqrt(2). (Found by
  // matching all 14 590 scenarios of the shipped 2-D files: each prints as "%.6g" of
  // straight + diagonal * float(sqrt 2); 1.2 % of them differ in the last digit from the exact
  // cost rounded, e.g. 100 + 96 sqrt 2 = 235.7645020, published 235.764.)
  constexpr double kSqrt2 = 1.41421356237309504880;
  const double float_sqrt2_error = kSqrt2 - static_cast<double>(static_cast<float>(kSqrt2));
  for (MovingAiScenario& s : out->scenarios) {
    if (fixed) {
      s.optimal_tolerance = 0.5 * std::pow(10.0, -printed.front().decimals);
    } else if (s.optimal > 0.0) {
      const double e = std::floor(std::log10(s.optimal));
      s.optimal_tolerance = 0.5 * std::pow(10.0, e - max_significant + 1);
    } else {
      s.optimal_tolerance = 0.0;
    }
    if (out->dimensions == 2) s.optimal_tolerance += float_sqrt2_error * s.optimal / kSqrt2;
  }
}

bool ParseScenario2D(const TextFile& file, std::string_view line, MovingAiScenario* s,
                     std::string_view* map_name, PrintedNumber* printed, std::string* error) {
  auto f = internal::SplitTabs(line);
  if (f.size() == 1) f = SplitBlanks(line);  // tolerate blank-separated files
  if (f.size() != 9) {
    return file.Fail(error,
                     "expected 9 tab-separated fields (bucket, map, width, height, start "
                     "x, start y, goal x, goal y, optimal), found " +
                         std::to_string(f.size()));
  }
  s->line = file.line_number();
  if (!ParseInt(f[0], &s->bucket) || s->bucket < 0) {
    return file.Fail(error, "bucket " + Quote(f[0]) + " is not an integer >= 0");
  }
  *map_name = f[1];
  if (!ParseInt(f[2], &s->map_width) || s->map_width <= 0) {
    return file.Fail(error, "map width " + Quote(f[2]) + " is not an integer > 0");
  }
  if (!ParseInt(f[3], &s->map_height) || s->map_height <= 0) {
    return file.Fail(error, "map height " + Quote(f[3]) + " is not an integer > 0");
  }
  if (!ParseCoordinate(file, f[4], "start x", &s->start.x, error) ||
      !ParseCoordinate(file, f[5], "start y", &s->start.y, error) ||
      !ParseCoordinate(file, f[6], "goal x", &s->goal.x, error) ||
      !ParseCoordinate(file, f[7], "goal y", &s->goal.y, error)) {
    return false;
  }
  s->start.z = s->goal.z = 0;
  for (const auto& [c, what] : {std::pair{s->start, "start"}, std::pair{s->goal, "goal"}}) {
    if (c.x >= s->map_width || c.y >= s->map_height) {
      return file.Fail(error, std::string(what) + " (" + std::to_string(c.x) + ", " +
                                  std::to_string(c.y) + ") is outside the " +
                                  std::to_string(s->map_width) + " x " +
                                  std::to_string(s->map_height) + " map the line names");
    }
  }
  if (!ParseCost(file, f[8], "optimal cost", &s->optimal, error)) return false;
  *printed = Printed(f[8]);
  return true;
}

bool ParseScenario3D(const TextFile& file, std::string_view line, MovingAiScenario* s,
                     PrintedNumber* printed, std::string* error) {
  const auto f = SplitBlanks(line);
  if (f.size() != 8) {
    return file.Fail(error, "expected 8 fields (sx sy sz gx gy gz cost ratio), found " +
                                std::to_string(f.size()));
  }
  s->line = file.line_number();
  if (!ParseCoordinate(file, f[0], "start x", &s->start.x, error) ||
      !ParseCoordinate(file, f[1], "start y", &s->start.y, error) ||
      !ParseCoordinate(file, f[2], "start z", &s->start.z, error) ||
      !ParseCoordinate(file, f[3], "goal x", &s->goal.x, error) ||
      !ParseCoordinate(file, f[4], "goal y", &s->goal.y, error) ||
      !ParseCoordinate(file, f[5], "goal z", &s->goal.z, error) ||
      !ParseCost(file, f[6], "optimal cost", &s->optimal, error) ||
      !ParseCost(file, f[7], "ratio", &s->ratio, error)) {
    return false;
  }
  *printed = Printed(f[6]);
  return true;
}

}  // namespace

bool LoadMovingAiMap(const std::string& path, VoxelGrid* out, std::string* error) {
  TextFile file;
  if (!file.Open(path, error)) return false;
  std::string_view line;
  if (!file.NextLine(&line)) return file.FailAtEnd(error, "empty file; expected 'type octile'");
  {
    const auto f = SplitBlanks(line);
    if (f.size() != 2 || f[0] != "type" || f[1] != "octile") {
      return file.Fail(error, "expected 'type octile', found " + Quote(line));
    }
  }
  int width = 0, height = 0;
  for (int k = 0; k < 2; ++k) {
    if (!file.NextLine(&line)) {
      return file.FailAtEnd(error, "file ends in the header; expected 'height H' and 'width W'");
    }
    const auto f = SplitBlanks(line);
    const std::string_view key = f.empty() ? std::string_view() : f[0];
    int* target = key == "height" ? &height : key == "width" ? &width : nullptr;
    if (target == nullptr || *target != 0) {
      const char* expected = height == 0 && width == 0 ? "'height H' or 'width W'"
                             : height == 0             ? "'height H'"
                                                       : "'width W'";
      return file.Fail(error, std::string("expected ") + expected + ", found " + Quote(line));
    }
    if (!ParseSizeLine(file, line, key, target, error)) return false;
  }
  if (!file.NextLine(&line))
    return file.FailAtEnd(error, "file ends in the header; expected 'map'");
  if (SplitBlanks(line) != std::vector<std::string_view>{"map"}) {
    return file.Fail(error, "expected 'map', found " + Quote(line));
  }
  if (!CheckCellCount(file, static_cast<std::int64_t>(width) * height, error)) return false;

  VoxelGrid grid(GridGeometry(width, height, 1, 1.0));
  const GridGeometry& g = grid.geometry();
  for (int y = 0; y < height; ++y) {
    if (!file.NextLine(&line)) {
      return file.FailAtEnd(error, "file ends after " + std::to_string(y) + " of " +
                                       std::to_string(height) + " map rows (height " +
                                       std::to_string(height) + ")");
    }
    if (static_cast<int>(line.size()) != width) {
      return file.Fail(error, "map row " + std::to_string(y) + " has " +
                                  std::to_string(line.size()) + " characters, expected width " +
                                  std::to_string(width));
    }
    for (int x = 0; x < width; ++x) {
      const int t = Terrain(line[static_cast<std::size_t>(x)]);
      if (t < 0) {
        return file.Fail(error, "bad character " +
                                    Quote(line.substr(static_cast<std::size_t>(x), 1)) +
                                    " at column " + std::to_string(x + 1) +
                                    " (valid: . G passable; @ O T S W blocked)");
      }
      grid.SetKnown(g.Id(x, y, 0), static_cast<float>(t));
    }
  }
  if (file.NextNonBlankLine(&line)) {
    return file.Fail(error, "unexpected content after the " + std::to_string(height) +
                                " map rows of height " + std::to_string(height) + ": " +
                                Quote(line));
  }
  *out = std::move(grid);
  return true;
}

bool LoadMovingAi3DMap(const std::string& path, VoxelGrid* out, std::string* error) {
  TextFile file;
  if (!file.Open(path, error)) return false;
  std::string_view line;
  if (!file.NextLine(&line)) return file.FailAtEnd(error, "empty file; expected 'voxel X Y Z'");
  const auto h = SplitBlanks(line);
  if (h.size() != 4 || h[0] != "voxel") {
    return file.Fail(error, "expected 'voxel X Y Z', found " + Quote(line));
  }
  int size[3];
  for (int i = 0; i < 3; ++i) {
    static constexpr const char* kAxis[3] = {"X", "Y", "Z"};
    if (!ParseInt(h[static_cast<std::size_t>(i + 1)], &size[i])) {
      return file.Fail(error, std::string("voxel size ") + kAxis[i] + " " +
                                  Quote(h[static_cast<std::size_t>(i + 1)]) + " is not an integer");
    }
    if (size[i] <= 0) {
      return file.Fail(error, std::string("voxel size ") + kAxis[i] + " = " +
                                  std::to_string(size[i]) + " must be > 0");
    }
  }
  if (!CheckCellCount(file, static_cast<std::int64_t>(size[0]) * size[1] * size[2], error)) {
    return false;
  }
  VoxelGrid grid(GridGeometry(size[0], size[1], size[2], 1.0));
  grid.FillKnown(0.0f);
  const GridGeometry& g = grid.geometry();
  while (file.NextNonBlankLine(&line)) {
    const auto f = SplitBlanks(line);
    if (f.size() != 3) {
      return file.Fail(error, "expected a blocked voxel 'x y z', found " + Quote(line));
    }
    int c[3];
    for (int i = 0; i < 3; ++i) {
      static constexpr const char* kAxis[3] = {"x", "y", "z"};
      if (!ParseInt(f[static_cast<std::size_t>(i)], &c[i])) {
        return file.Fail(error, std::string("voxel ") + kAxis[i] + " " +
                                    Quote(f[static_cast<std::size_t>(i)]) + " is not an integer");
      }
      if (c[i] < 0 || c[i] >= size[i]) {
        return file.Fail(error, "voxel (" + Join(f) + ") is outside the map: " + kAxis[i] +
                                    " must be in [0, " + std::to_string(size[i]) + ")");
      }
    }
    grid.SetKnown(g.Id(c[0], c[1], c[2]), 1.0f);
  }
  *out = std::move(grid);
  return true;
}

bool LoadMovingAiScenarios(const std::string& path, MovingAiScenarioFile* out, std::string* error) {
  TextFile file;
  if (!file.Open(path, error)) return false;
  std::string_view line;
  if (!file.NextLine(&line)) return file.FailAtEnd(error, "empty file; expected 'version 1'");
  {
    const auto f = SplitBlanks(line);
    double version = 0.0;
    if (f.size() != 2 || f[0] != "version" || !ParseDouble(f[1], &version)) {
      return file.Fail(error, "expected 'version 1', found " + Quote(line));
    }
    if (version != 1.0) {
      return file.Fail(error, "unsupported scenario version " + Quote(f[1]) + " (expected 1)");
    }
  }
  MovingAiScenarioFile result;
  std::vector<PrintedNumber> printed;
  if (!file.NextNonBlankLine(&line)) {
    *out = std::move(result);
    return true;
  }
  // A 3-D file's second line names the map: one field, no tabs.
  const auto first = SplitBlanks(line);
  result.dimensions = first.size() == 1 && line.find('\t') == std::string_view::npos ? 3 : 2;
  if (result.dimensions == 3) {
    result.map_name = std::string(first[0]);
    if (!file.NextNonBlankLine(&line)) {
      *out = std::move(result);
      return true;
    }
  }
  do {
    MovingAiScenario s;
    PrintedNumber p;
    if (result.dimensions == 2) {
      std::string_view map_name;
      if (!ParseScenario2D(file, line, &s, &map_name, &p, error)) return false;
      if (result.scenarios.empty()) result.map_name = std::string(map_name);
    } else if (!ParseScenario3D(file, line, &s, &p, error)) {
      return false;
    }
    result.scenarios.push_back(s);
    printed.push_back(p);
  } while (file.NextNonBlankLine(&line));
  SetTolerances(printed, &result);
  *out = std::move(result);
  return true;
}

bool CheckScenariosFitMap(const MovingAiScenarioFile& scenarios, const std::string& scen_path,
                          const GridGeometry& geometry, std::string* error) {
  auto fail = [&](const MovingAiScenario& s, const std::string& what) {
    if (error) *error = scen_path + ":" + std::to_string(s.line) + ": " + what;
    return false;
  };
  const std::string size = std::to_string(geometry.nx()) + " x " + std::to_string(geometry.ny()) +
                           (scenarios.dimensions == 3 ? " x " + std::to_string(geometry.nz()) : "");
  for (const MovingAiScenario& s : scenarios.scenarios) {
    if (scenarios.dimensions == 2 &&
        (s.map_width != geometry.nx() || s.map_height != geometry.ny())) {
      return fail(s, "the scenario is for a " + std::to_string(s.map_width) + " x " +
                         std::to_string(s.map_height) + " map, but the map is " + size);
    }
    if (!geometry.Contains(s.start)) {
      return fail(s, "start " + ToString(s.start) + " is outside the " + size + " map");
    }
    if (!geometry.Contains(s.goal)) {
      return fail(s, "goal " + ToString(s.goal) + " is outside the " + size + " map");
    }
  }
  return true;
}

}  // namespace riskplan
