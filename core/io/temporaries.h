// Temporary files and folders that must not outlive the process. Each atomic writer
// (atomic_file.h, result_folder.h) registers its temporary while it exists; if the process is
// ended by SIGINT, SIGTERM, SIGHUP or SIGPIPE, the handler that InstallTemporaryCleanup() sets
// removes every registered temporary (a folder with all it holds) and then ends the process with
// the signal's default action, so the exit status still says which signal it was. Normal exits
// remove them through the writers' destructors.
//
// At most kMaxTemporaries are registered at once; registering more fails (the caller reports it).
// The handler uses only async-signal-safe calls (unlink, rmdir, openat, getdents64).
#pragma once

#include <string>

namespace riskplan {

inline constexpr int kMaxTemporaries = 64;

// Registers `path` (absolute or relative to the working directory at the time of the call).
// Returns false when the table is full or the path is too long.
bool RegisterTemporary(const std::string& path);
// Forgets `path` (after it was renamed into place or removed). Unknown paths are ignored.
void UnregisterTemporary(const std::string& path);
// Removes every registered temporary now (async-signal-safe); used by the signal handler.
void RemoveRegisteredTemporaries();
// Sets the handlers for SIGINT, SIGTERM, SIGHUP and SIGPIPE (once per process).
void InstallTemporaryCleanup();

}  // namespace riskplan
