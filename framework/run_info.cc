#include "riskplan/framework/run_info.h"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>

#include "riskplan/revision.h"  // generated at build time: cmake/RiskplanRevision.cmake

// Set by experiments/CMakeLists.txt for this file only.
#ifndef RISKPLAN_VERSION
#define RISKPLAN_VERSION "unknown"
#endif

namespace riskplan::experiments {
namespace {

std::string Host() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string Cpu() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) {
        const std::size_t start = line.find_first_not_of(' ', colon + 1);
        if (start != std::string::npos) return line.substr(start);
      }
    }
  }
  return "unknown";
}

std::string NowUtc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

RunInfo CurrentRunInfo(const std::string& program) {
  RunInfo info;
  info.program = program;
  info.version = RISKPLAN_VERSION;
  info.git_revision = RISKPLAN_GIT_REVISION;
  info.host = Host();
  info.cpu = Cpu();
  info.started_utc = NowUtc();
  return info;
}

std::string VersionString() {
  return std::string("riskplan ") + RISKPLAN_VERSION + " (" + RISKPLAN_GIT_REVISION + ")";
}

std::string RunInfoComment(const RunInfo& info) {
  std::ostringstream s;
  s << "# " << info.program << "\n"
    << "# version " << info.version << "\n"
    << "# git_revision " << info.git_revision << "\n"
    << "# host " << info.host << "\n"
    << "# cpu " << info.cpu << "\n"
    << "# started_utc " << info.started_utc << "\n";
  return s.str();
}

std::string CommentLines(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    out += line.empty() ? "#" : "# " + line;
    out += '\n';
  }
  return out;
}

}  // namespace riskplan::experiments
