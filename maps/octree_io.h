// OctoMap's file formats, read and written so that the maps open in octovis:
//   .bt  "# Octomap OcTree binary file": the maximum-likelihood tree, 2 bits per child (free,
//        occupied, inner); on reading, free / occupied leaves take the reader's clamping_min /
//        clamping_max (SensorModelOptions).
//   .ot  "# Octomap OcTree file": the full tree, one float log-odds and one child byte per node.
// The format is chosen by the first line, not the file name. The header and the whole node
// structure are validated before OctoMap sees the data, so a truncated or corrupt file gives an
// error naming the file (and the header line or byte offset) instead of OctoMap's stderr noise or
// a crash.
#pragma once

#include <octomap/OcTree.h>

#include <memory>
#include <string>

#include "riskplan/maps/sensor_model.h"

namespace riskplan::maps {

enum class OcTreeFileFormat { kBinary, kFull };

// Reads `path` into a new OcTree with `sensor`'s model. nullptr and a message
// ("path:line: ..." or "path: truncated ...") on failure.
std::unique_ptr<octomap::OcTree> ReadOcTree(const std::string& path,
                                            const SensorModelOptions& sensor, std::string* error);

// Writes `tree` to `path` in the format its extension names (".bt" or ".ot"; anything else is an
// error). The file appears complete or not at all (temporary file + rename). The tree is not
// modified (.bt is written from a maximum-likelihood, pruned copy).
bool WriteOcTree(const octomap::OcTree& tree, const std::string& path, std::string* error);
bool WriteOcTree(const octomap::OcTree& tree, const std::string& path, OcTreeFileFormat format,
                 std::string* error);

}  // namespace riskplan::maps
