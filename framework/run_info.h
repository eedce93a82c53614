// What makes an experiment's output self-describing (style.md, OMPL's benchmark log): program,
// version, git revision, host, CPU and start time, written as "# key value" comment lines at the
// top of every record file, before the options and the measurements.
#pragma once

#include <string>

namespace riskplan::experiments {

struct RunInfo {
  std::string program;       // e.g. "riskplan scenarios"
  std::string version;       // the CMake project version
  std::string git_revision;  // `git describe --always --dirty` at build time, or "unknown"
  std::string host;
  std::string cpu;          // /proc/cpuinfo "model name", or "unknown"
  std::string started_utc;  // ISO 8601, e.g. 2026-12-12T17:28:21Z
};

// The version and revision this binary was built from, and the current host and time.
RunInfo CurrentRunInfo(const std::string& program);
// "riskplan <version> (<git revision>)"
std::string VersionString();

// The header block: "# <program>" then "# version ...", "# git_revision ...", "# host ...",
// "# cpu ...", "# started_utc ...", one per line, each ending in '\n'.
std::string RunInfoComment(const RunInfo& info);
// Every line of `text` prefixed with "# " (empty lines become "#").
std::string CommentLines(const std::string& text);

}  // namespace riskplan::experiments
