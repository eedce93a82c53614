// Writing a file so that it appears complete or not at all: the text goes to a temporary file in
// the same directory ("<path>.tmp.<pid>.<n>"), which Commit() flushes, syncs and renames over
// `path` (rename is atomic within one file system). If Commit() is not reached or fails, the
// destructor removes the temporary, so a failed run leaves neither a half-written file nor a
// stray temporary; an existing file at `path` is untouched until the rename. A process killed
// mid-write leaves only the temporary, never a truncated `path`.
#pragma once

#include <fstream>
#include <ostream>
#include <string>

namespace riskplan {

class AtomicFileWriter {
 public:
  AtomicFileWriter() = default;
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter() { Abandon(); }

  // Creates the temporary next to `path`. Errors: "path: cannot create <temp>: <reason>".
  bool Open(const std::string& path, std::string* error);
  // Where to write; valid between Open and Commit / Abandon.
  std::ostream& stream() { return out_; }
  // Flushes, syncs and renames the temporary over the destination. Errors name the file and the
  // system's reason (e.g. "No space left on device"); the temporary is removed on failure.
  bool Commit(std::string* error);
  // Removes the temporary (if any) without touching the destination.
  void Abandon();

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }
  bool is_open() const { return !temp_path_.empty(); }

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream out_;
};

}  // namespace riskplan
