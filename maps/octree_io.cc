#include "riskplan/maps/octree_io.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "riskplan/core/io/atomic_file.h"
#include "riskplan/core/io/input_file.h"

namespace riskplan::maps {
namespace {

constexpr const char* kBinaryHeader = "# Octomap OcTree binary file";
constexpr const char* kFullHeader = "# Octomap OcTree file";
constexpr unsigned kTreeDepth = 16;

struct Header {
  OcTreeFileFormat format = OcTreeFileFormat::kBinary;
  std::string id;
  unsigned long long size = 0;
  double resolution = 0.0;
  std::size_t data_offset = 0;  // first byte after the "data" line
};

bool ReadWholeFile(const std::string& path, std::string* out, std::string* error) {
  // Bounded: a device is refused and a pipe read only up to a limit (core/io/input_file.h).
  return ReadInputFile(path, out, error);
}

// Parses the text header (AbstractOcTree::readHeader's grammar: "id", "size", "res" lines,
// comments, then "data").
bool ParseHeader(const std::string& path, const std::string& bytes, Header* h, std::string* error) {
  std::size_t pos = 0;
  int line_number = 0;
  auto next_line = [&](std::string* line) {
    if (pos >= bytes.size()) return false;
    std::size_t end = bytes.find('\n', pos);
    const bool last = end == std::string::npos;
    if (last) end = bytes.size();
    *line = bytes.substr(pos, end - pos);
    if (!line->empty() && line->back() == '\r') line->pop_back();
    pos = last ? end : end + 1;
    ++line_number;
    return true;
  };
  auto fail = [&](const std::string& what) {
    *error = path + ":" + std::to_string(line_number) + ": " + what;
    return false;
  };
  std::string line;
  if (!next_line(&line)) {
    *error = path + ": empty file, not an OctoMap .bt or .ot file";
    return false;
  }
  if (line.rfind(kBinaryHeader, 0) == 0) {
    h->format = OcTreeFileFormat::kBinary;
  } else if (line.rfind(kFullHeader, 0) == 0) {
    h->format = OcTreeFileFormat::kFull;
  } else {
    return fail("not an OctoMap file: the first line must start with '" +
                std::string(kBinaryHeader) + "' (.bt) or '" + kFullHeader + "' (.ot)");
  }
  bool have_size = false;
  while (next_line(&line)) {
    std::istringstream tokens(line);
    std::string key;
    if (!(tokens >> key) || key[0] == '#') continue;
    if (key == "data") {
      if (h->id.empty()) return fail("header has no 'id' line");
      if (!have_size) return fail("header has no 'size' line");
      if (!(h->resolution > 0.0)) return fail("header has no 'res' line");
      h->data_offset = pos;
      return true;
    }
    std::string value, extra;
    if (!(tokens >> value) || (tokens >> extra)) {
      return fail("header line '" + line + "' must be '<keyword> <value>'");
    }
    if (key == "id") {
      h->id = value;
    } else if (key == "size") {
      char* end = nullptr;
      errno = 0;
      h->size = std::strtoull(value.c_str(), &end, 10);
      if (*end != '\0' || value[0] == '-' || errno != 0) {
        return fail("size '" + value + "' is not a node count");
      }
      have_size = true;
    } else if (key == "res") {
      char* end = nullptr;
      h->resolution = std::strtod(value.c_str(), &end);
      if (*end != '\0' || !std::isfinite(h->resolution) || !(h->resolution > 0.0)) {
        return fail("res '" + value + "' must be a finite resolution > 0 (metres)");
      }
    }
    // Other keywords are skipped, as OctoMap does.
  }
  *error = path + ": header ends without a 'data' line (file truncated?)";
  return false;
}

// Walks the node structure without building anything: bounds, depth and node count.
class StructureCheck {
 public:
  StructureCheck(const std::string& path, const std::string& bytes, std::size_t offset)
      : path_(path), bytes_(bytes), pos_(offset) {}

  // .bt: per node two bytes of 2-bit child codes (01 free leaf, 10 occupied leaf, 11 inner).
  bool Binary(unsigned depth, std::string* error) {
    if (!Need(2, error)) return false;
    const unsigned char lo = static_cast<unsigned char>(bytes_[pos_]);
    const unsigned char hi = static_cast<unsigned char>(bytes_[pos_ + 1]);
    pos_ += 2;
    bool inner[8];
    for (int i = 0; i < 8; ++i) {
      const unsigned code = ((i < 4 ? lo : hi) >> (2 * (i % 4))) & 3u;
      inner[i] = code == 3u;
      if (code != 0) ++nodes_;
      if (inner[i] && depth + 1 >= kTreeDepth) {
        return Corrupt(error, "an inner node below the octree's 16 levels");
      }
    }
    for (int i = 0; i < 8; ++i) {
      if (inner[i] && !Binary(depth + 1, error)) return false;
    }
    return true;
  }

  // .ot: per node a float log-odds and a child-existence byte, depth first.
  bool Full(unsigned depth, std::string* error) {
    if (!Need(5, error)) return false;
    float value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(value));
    if (!std::isfinite(value)) return Corrupt(error, "a non-finite log-odds value");
    const unsigned char children = static_cast<unsigned char>(bytes_[pos_ + 4]);
    pos_ += 5;
    ++nodes_;
    if (children != 0 && depth >= kTreeDepth) {
      return Corrupt(error, "children below the octree's 16 levels");
    }
    for (int i = 0; i < 8; ++i) {
      if ((children >> i) & 1u) {
        if (!Full(depth + 1, error)) return false;
      }
    }
    return true;
  }

  void CountRoot() { ++nodes_; }
  unsigned long long nodes() const { return nodes_; }
  std::size_t pos() const { return pos_; }

 private:
  bool Need(std::size_t n, std::string* error) {
    if (pos_ + n <= bytes_.size()) return true;
    *error = path_ + ": truncated: the tree data ends at byte " + std::to_string(bytes_.size()) +
             " inside node " + std::to_string(nodes_ + 1);
    return false;
  }
  bool Corrupt(std::string* error, const std::string& what) {
    *error = path_ + ": corrupt tree data: " + what + " at byte " + std::to_string(pos_);
    return false;
  }

  const std::string& path_;
  const std::string& bytes_;
  std::size_t pos_;
  unsigned long long nodes_ = 0;
};

// OccupancyOcTreeBase::writeBinaryNode's encoding, written here because Debian's liboctomap is
// built with debug output and prints to stderr from writeBinaryConst.
void WriteBinaryNode(const octomap::OcTree& t, const octomap::OcTreeNode* node, std::ostream& s) {
  unsigned char bytes[2] = {0, 0};
  for (unsigned i = 0; i < 8; ++i) {
    if (!t.nodeChildExists(node, i)) continue;
    const octomap::OcTreeNode* child = t.getNodeChild(node, i);
    const unsigned code = t.nodeHasChildren(child) ? 3u : t.isNodeOccupied(child) ? 2u : 1u;
    bytes[i / 4] = static_cast<unsigned char>(bytes[i / 4] | (code << (2 * (i % 4))));
  }
  s.write(reinterpret_cast<const char*>(bytes), 2);
  for (unsigned i = 0; i < 8; ++i) {
    if (t.nodeChildExists(node, i) && t.nodeHasChildren(t.getNodeChild(node, i))) {
      WriteBinaryNode(t, t.getNodeChild(node, i), s);
    }
  }
}

}  // namespace

std::unique_ptr<octomap::OcTree> ReadOcTree(const std::string& path,
                                            const SensorModelOptions& sensor, std::string* error) {
  std::string scratch;
  if (error == nullptr) error = &scratch;
  if (!sensor.IsValid(error)) {
    *error = path + ": " + *error;
    return nullptr;
  }
  std::string bytes;
  Header h;
  if (!ReadWholeFile(path, &bytes, error) || !ParseHeader(path, bytes, &h, error)) return nullptr;
  if (h.format == OcTreeFileFormat::kFull && h.id != "OcTree") {
    *error = path + ": tree type '" + h.id + "' is not supported (only OcTree)";
    return nullptr;
  }
  StructureCheck check(path, bytes, h.data_offset);
  if (h.size > 0) {
    if (h.format == OcTreeFileFormat::kBinary) {
      check.CountRoot();
      if (!check.Binary(0, error)) return nullptr;
    } else if (!check.Full(0, error)) {
      return nullptr;
    }
  }
  if (check.nodes() != h.size) {
    *error = path + ": the header's size " + std::to_string(h.size) + " does not match the " +
             std::to_string(check.nodes()) + " nodes in the data";
    return nullptr;
  }
  if (check.pos() != bytes.size()) {
    *error = path + ": " + std::to_string(bytes.size() - check.pos()) +
             " unexpected bytes after the tree data";
    return nullptr;
  }
  auto tree = std::make_unique<octomap::OcTree>(h.resolution);
  sensor.ApplyTo(tree.get());
  if (h.size > 0) {
    std::istringstream in(bytes.substr(h.data_offset));
    if (h.format == OcTreeFileFormat::kBinary) {
      tree->readBinaryData(in);
    } else {
      tree->readData(in);
    }
    if (!in || tree->size() != h.size) {
      *error = path + ": OctoMap could not read the tree data";
      return nullptr;
    }
  }
  return tree;
}

bool WriteOcTree(const octomap::OcTree& tree, const std::string& path, std::string* error) {
  auto ends_with = [&](const char* suffix) {
    const std::size_t n = std::strlen(suffix);
    return path.size() >= n && path.compare(path.size() - n, n, suffix) == 0;
  };
  if (ends_with(".bt")) return WriteOcTree(tree, path, OcTreeFileFormat::kBinary, error);
  if (ends_with(".ot")) return WriteOcTree(tree, path, OcTreeFileFormat::kFull, error);
  if (error) *error = path + ": unknown map file extension (use .bt or .ot)";
  return false;
}

bool WriteOcTree(const octomap::OcTree& tree, const std::string& path, OcTreeFileFormat format,
                 std::string* error) {
  AtomicFileWriter out;
  if (!out.Open(path, error)) return false;
  if (format == OcTreeFileFormat::kBinary) {
    octomap::OcTree copy(tree);
    copy.toMaxLikelihood();
    copy.prune();
    std::ostream& s = out.stream();
    s << kBinaryHeader
      << "\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
      << "id " << copy.getTreeType() << "\nsize " << copy.size() << "\nres " << copy.getResolution()
      << "\ndata\n";
    if (copy.getRoot() != nullptr) WriteBinaryNode(copy, copy.getRoot(), s);
  } else {
    tree.write(out.stream());
  }
  return out.Commit(error);
}

}  // namespace riskplan::maps
