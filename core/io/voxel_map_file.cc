#include "riskplan/core/io/voxel_map_file.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "riskplan/core/io/atomic_file.h"
#include "riskplan/core/io/internal/text_file.h"
#include "riskplan/core/memory_budget.h"

namespace riskplan {
namespace {

using internal::ParseDouble;
using internal::ParseInt;
using internal::Quote;
using internal::SplitBlanks;
using internal::TextFile;

// Next line that is neither blank nor a comment.
bool NextContentLine(TextFile* file, std::string_view* line) {
  while (file->NextNonBlankLine(line)) {
    const std::size_t first = line->find_first_not_of(" \t");
    if ((*line)[first] != '#') return true;
  }
  return false;
}

// Reads the header line "<key> <n values>".
bool HeaderLine(TextFile* file, const char* key, std::size_t n, std::vector<std::string_view>* f,
                const char* syntax, std::string* error) {
  std::string_view line;
  if (!NextContentLine(file, &line)) {
    return file->FailAtEnd(error,
                           std::string("file ends in the header; expected '") + syntax + "'");
  }
  *f = SplitBlanks(line);
  if (f->empty() || (*f)[0] != key || f->size() != n + 1) {
    return file->Fail(error, std::string("expected '") + syntax + "', found " + Quote(line));
  }
  return true;
}

bool ParseFinite(const TextFile& file, std::string_view token, const std::string& what,
                 double* value, std::string* error) {
  if (!ParseDouble(token, value))
    return file.Fail(error, what + " " + Quote(token) + " is not a number");
  if (!std::isfinite(*value))
    return file.Fail(error, what + " " + Quote(token) + " must be finite");
  return true;
}

bool ParseProbability(const TextFile& file, std::string_view token, const std::string& what,
                      float* value, std::string* error) {
  double p;
  if (!ParseFinite(file, token, what, &p, error)) return false;
  if (!(p >= 0.0 && p <= 1.0)) {
    return file.Fail(error, what + " " + Quote(token) + " is not a probability in [0, 1]");
  }
  // Parsed as float directly, so the writer's shortest float text reads back bit-exactly; a value
  // below the float range (e.g. 1e-50) is out of range for from_chars and rounds via the double.
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, *value);
  if (r.ec != std::errc() || r.ptr != end) *value = static_cast<float>(p);
  return true;
}

template <class T>
void Append(std::string* out, T value) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  out->append(buf, r.ptr);
}

}  // namespace

bool LoadVoxelMap(const std::string& path, VoxelGrid* out, std::string* error) {
  TextFile file;
  if (!file.Open(path, error)) return false;
  std::string_view line;
  if (!file.NextLine(&line)) {
    return file.FailAtEnd(error, std::string("empty file; expected '") + kVoxelMapMagic + " 1'");
  }
  {
    const auto f = SplitBlanks(line);
    if (f.size() != 2 || f[0] != kVoxelMapMagic) {
      return file.Fail(error,
                       std::string("expected '") + kVoxelMapMagic + " 1', found " + Quote(line));
    }
    int version = 0;
    if (!ParseInt(f[1], &version) || version != 1) {
      return file.Fail(error, "unsupported format version " + Quote(f[1]) + " (expected 1)");
    }
  }
  std::vector<std::string_view> f;
  int size[3];
  if (!HeaderLine(&file, "size", 3, &f, "size NX NY NZ", error)) return false;
  for (int i = 0; i < 3; ++i) {
    static constexpr const char* kAxis[3] = {"NX", "NY", "NZ"};
    const std::string_view t = f[static_cast<std::size_t>(i + 1)];
    if (!ParseInt(t, &size[i])) {
      return file.Fail(error,
                       std::string("size ") + kAxis[i] + " " + Quote(t) + " is not an integer");
    }
    if (size[i] <= 0) {
      return file.Fail(error, std::string("size ") + kAxis[i] + " = " + std::to_string(size[i]) +
                                  " must be > 0");
    }
  }
  const std::int64_t cells = static_cast<std::int64_t>(size[0]) * size[1] * size[2];
  if (cells > std::numeric_limits<VertexId>::max()) {
    return file.Fail(error, "size " + std::to_string(cells) +
                                " cells is more than the 2^31 - 1 a graph can index");
  }
  if (const std::string over = CheckMemoryBudget(static_cast<double>(cells) * kBytesPerMapCell,
                                                 "size " + std::to_string(cells) + " cells");
      !over.empty()) {
    return file.Fail(error, over);
  }
  double resolution;
  if (!HeaderLine(&file, "resolution", 1, &f, "resolution R", error) ||
      !ParseFinite(file, f[1], "resolution", &resolution, error)) {
    return false;
  }
  if (!(resolution > 0.0)) return file.Fail(error, "resolution " + Quote(f[1]) + " must be > 0");
  Point3 origin;
  if (!HeaderLine(&file, "origin", 3, &f, "origin X Y Z", error) ||
      !ParseFinite(file, f[1], "origin x", &origin.x, error) ||
      !ParseFinite(file, f[2], "origin y", &origin.y, error) ||
      !ParseFinite(file, f[3], "origin z", &origin.z, error)) {
    return false;
  }
  if (!HeaderLine(&file, "default", 1, &f, "default unknown|P", error)) return false;
  const bool default_unknown = f[1] == "unknown";
  float default_occupancy = 0.0f;
  if (!default_unknown &&
      !ParseProbability(file, f[1], "default occupancy", &default_occupancy, error)) {
    return false;
  }
  if (!HeaderLine(&file, "cells", 0, &f, "cells", error)) return false;

  VoxelGrid grid(GridGeometry(size[0], size[1], size[2], resolution, origin));
  if (!default_unknown) grid.FillKnown(default_occupancy);
  const GridGeometry& g = grid.geometry();
  std::vector<bool> listed(static_cast<std::size_t>(cells), false);
  while (NextContentLine(&file, &line)) {
    f = SplitBlanks(line);
    if (f.size() != 4) {
      return file.Fail(error, "expected a cell 'x y z P' or 'x y z unknown', found " + Quote(line));
    }
    Cell c;
    int* axis[3] = {&c.x, &c.y, &c.z};
    for (int i = 0; i < 3; ++i) {
      static constexpr const char* kAxis[3] = {"x", "y", "z"};
      const std::string_view t = f[static_cast<std::size_t>(i)];
      if (!ParseInt(t, axis[i])) {
        return file.Fail(error,
                         std::string("cell ") + kAxis[i] + " " + Quote(t) + " is not an integer");
      }
      if (*axis[i] < 0 || *axis[i] >= size[i]) {
        return file.Fail(error, "cell " + ToString(c) + " is outside the map: " + kAxis[i] +
                                    " must be in [0, " + std::to_string(size[i]) + ")");
      }
    }
    const CellId id = g.Id(c);
    if (listed[static_cast<std::size_t>(id)]) {
      return file.Fail(error, "cell " + ToString(c) + " is listed twice");
    }
    listed[static_cast<std::size_t>(id)] = true;
    if (f[3] == "unknown") {
      grid.SetUnknown(id);
    } else {
      float p;
      if (!ParseProbability(file, f[3], "occupancy", &p, error)) return false;
      grid.SetKnown(id, p);
    }
  }
  *out = std::move(grid);
  return true;
}

bool SaveVoxelMap(const VoxelGrid& grid, const std::string& path, std::string* error) {
  const GridGeometry& g = grid.geometry();
  if (g.NumCells() <= 0) {
    if (error) *error = path + ": the grid is empty (no geometry); nothing to save";
    return false;
  }
  // The most frequent value becomes the default. Key: the occupancy's bits, or ~0 for unknown.
  constexpr std::uint64_t kUnknownKey = ~std::uint64_t{0};
  auto key_of = [&](CellId c) -> std::uint64_t {
    if (!grid.IsKnown(c)) return kUnknownKey;
    const float p = grid.Occupancy(c);
    std::uint32_t bits;
    std::memcpy(&bits, &p, sizeof bits);
    return bits;
  };
  std::unordered_map<std::uint64_t, std::int64_t> counts;
  for (CellId c = 0; c < g.NumCells(); ++c) {
    if (grid.IsKnown(c) && !(grid.Occupancy(c) >= 0.0f && grid.Occupancy(c) <= 1.0f)) {
      if (error) {
        *error = path + ": cell " + ToString(g.CellOf(c)) + " has occupancy " +
                 std::to_string(grid.Occupancy(c)) + ", not a probability in [0, 1]; not saved";
      }
      return false;
    }
    ++counts[key_of(c)];
  }
  std::uint64_t default_key = kUnknownKey;
  std::int64_t best = -1;
  for (const auto& [k, n] : counts) {
    if (n > best || (n == best && k < default_key)) {
      best = n;
      default_key = k;
    }
  }

  AtomicFileWriter writer;
  if (!writer.Open(path, error)) return false;
  std::string text;
  text += kVoxelMapMagic;
  text += " 1\nsize ";
  Append(&text, g.nx());
  text += ' ';
  Append(&text, g.ny());
  text += ' ';
  Append(&text, g.nz());
  text += "\nresolution ";
  Append(&text, g.resolution());
  text += "\norigin ";
  Append(&text, g.origin().x);
  text += ' ';
  Append(&text, g.origin().y);
  text += ' ';
  Append(&text, g.origin().z);
  text += "\ndefault ";
  if (default_key == kUnknownKey) {
    text += "unknown";
  } else {
    float p;
    const std::uint32_t bits = static_cast<std::uint32_t>(default_key);
    std::memcpy(&p, &bits, sizeof p);
    Append(&text, p);
  }
  text += "\ncells\n";
  std::ostream& out = writer.stream();
  for (CellId id = 0; id < g.NumCells(); ++id) {
    if (key_of(id) == default_key) continue;
    const Cell c = g.CellOf(id);
    Append(&text, c.x);
    text += ' ';
    Append(&text, c.y);
    text += ' ';
    Append(&text, c.z);
    text += ' ';
    if (grid.IsKnown(id)) {
      Append(&text, grid.Occupancy(id));
    } else {
      text += "unknown";
    }
    text += '\n';
    if (text.size() > (1u << 20)) {
      out << text;
      text.clear();
    }
  }
  out << text;
  return writer.Commit(error);
}

}  // namespace riskplan
