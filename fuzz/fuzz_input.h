// Shared by the libFuzzer targets: most riskplan loaders read a path, so each input is written
// to one scratch file per process (in /dev/shm when it exists) and the loader reads it back.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <set>
#include <string>

#include "riskplan/core/memory_budget.h"

namespace riskplan::fuzz {

// The fuzzers run with a memory budget of 64 MiB instead of the default 4 GiB: an input that
// declares a map of a few GiB within the default budget is legitimate for riskplan but would
// only spend the fuzzer's time filling memory (found as a 10 s time-out on "voxel 11000002 1 8").
// Larger declared sizes still reach the budget check, which is what the fuzzers exercise.
inline const bool kFuzzMemoryBudgetSet = (SetMemoryBudgetInBytes(64.0 * 1024 * 1024), true);

// The scratch files of this process, removed when it exits normally (a crash leaves its input in
// the scratch file for a look, besides libFuzzer's own copy in the findings folder).
struct ScratchFiles {
  std::set<std::string> paths;
  ~ScratchFiles() {
    for (const std::string& path : paths) std::remove(path.c_str());
  }
};
inline ScratchFiles& Scratch() {
  static ScratchFiles files;
  return files;
}

// Writes the fuzzer's bytes to the process's scratch file with the given extension and returns
// its path (the same path for every call with that extension).
inline std::string WriteInput(const std::uint8_t* data, std::size_t size, const char* extension) {
  const char* dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path =
      std::string(dir) + "/riskplan-fuzz-" + std::to_string(::getpid()) + extension;
  Scratch().paths.insert(path);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) __builtin_trap();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) __builtin_trap();
  std::fclose(f);
  return path;
}

// A loader that failed must say why: an empty message is a finding.
inline void CheckError(bool ok, const std::string& error) {
  if (!ok && error.empty()) __builtin_trap();
}

}  // namespace riskplan::fuzz
