// Writing a file so that it appears complete or not at all: the text goes to a temporary file in
// the same directory ("<path>.tmp.<pid>.<n>"), which Commit() flushes, syncs and renames over
// `path` (rename is atomic within one file system). If Commit() is not reached or fails, the
// destructor removes the temporary, so a failed run leaves neither a half-written file nor a
// stray temporary; an existing file at `path` is untouched until the rename. A process ended by
// SIGINT / SIGTERM / SIGHUP removes its temporaries too (temporaries.h); one killed by SIGKILL
// leaves only the temporary, never a truncated `path`.
//
// Only regular files are replaced. A destination that is a symbolic link, a device, a FIFO, a
// socket or a folder is refused with a message (riskplan never follows the link and never turns
// /dev/null or a pipe into a file); write to the link's target by naming it.
#pragma once

#include <fstream>
#include <initializer_list>
#include <ostream>
#include <string>

namespace riskplan {

class AtomicFileWriter {
 public:
  AtomicFileWriter() = default;
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter() { Abandon(); }

  // Checks the destination (see above) and creates the temporary next to `path`.
  // Errors: "path: is a symbolic link; ...", "path: cannot create <temp>: <reason>".
  bool Open(const std::string& path, std::string* error);
  // Where to write; valid between Open and Commit / Abandon.
  std::ostream& stream() { return out_; }
  // Flushes, syncs and renames the temporary over the destination. Errors name the file and the
  // system's reason (e.g. "No space left on device"); the temporary is removed on failure.
  bool Commit(std::string* error);
  // Commits several files together: every one is flushed and synced before the first is
  // renamed, so a write error (a full disk) leaves none of them replaced.
  static bool CommitAll(std::initializer_list<AtomicFileWriter*> writers, std::string* error);
  // Removes the temporary (if any) without touching the destination.
  void Abandon();

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }
  bool is_open() const { return !temp_path_.empty(); }

 private:
  bool Finish(std::string* error);   // flush, close, fsync
  bool Publish(std::string* error);  // rename over the destination

  std::string path_;
  std::string temp_path_;
  std::ofstream out_;
  bool finished_ = false;
};

// Writes `contents` to `path` with an AtomicFileWriter.
bool WriteFileAtomically(const std::string& path, const std::string& contents, std::string* error);

// Empty when `path` may be written by an AtomicFileWriter (absent, or a regular file); otherwise
// "path: is a symbolic link ..." / "path: is a character device ...".
std::string CheckReplaceableFile(const std::string& path);

}  // namespace riskplan
