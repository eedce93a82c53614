// A folder of results that appears whole or not at all, and replaces only what riskplan wrote.
//
// Open() checks the destination and makes a temporary folder next to it ("<path>.tmp.<pid>.<n>");
// the caller writes every file into temp_path(); Commit() adds the marker file
// kResultFolderMarker, syncs, and moves the folder into place:
//   - the destination is absent or an empty folder: one rename;
//   - the destination is a result folder riskplan wrote (it holds the marker) and `overwrite` is
//     set: the two folders are exchanged atomically (renameat2 RENAME_EXCHANGE), then the old set
//     is removed. On a file system without the exchange, the old folder is renamed aside
//     ("<path>.old.<pid>"), the new one renamed in, and the old one removed; a kill between the
//     two renames leaves the old set complete under the aside name.
// So a kill at any moment leaves the old set or the new one complete, never a mix. The temporary
// is registered for removal on SIGINT / SIGTERM (temporaries.h) and removed by the destructor when
// Commit() is not reached, together with any parent folders Open() created.
//
// Refused, whatever `overwrite` says: "/", ".", "..", the home folder, the working folder or one
// of its parents, a symbolic link, a plain file or other non-folder, and a non-empty folder
// without the marker (files riskplan did not write).
#pragma once

#include <string>
#include <vector>

namespace riskplan {

inline constexpr const char* kResultFolderMarker = ".riskplan-results";

class ResultFolder {
 public:
  ResultFolder() = default;
  ResultFolder(const ResultFolder&) = delete;
  ResultFolder& operator=(const ResultFolder&) = delete;
  ~ResultFolder() { Abandon(); }

  // `flag` names the option in messages ("--out").
  bool Open(const std::string& path, bool overwrite, const std::string& flag, std::string* error);
  // The folder to write into until Commit().
  const std::string& temp_path() const { return temp_path_; }
  const std::string& path() const { return path_; }
  // A path under temp_path() as it will be named after Commit() (for "wrote ..." lines).
  std::string FinalName(const std::string& temp_file) const;
  bool Commit(std::string* error);
  void Abandon();

 private:
  std::string path_;
  std::string temp_path_;
  std::vector<std::string> created_parents_;  // innermost first
  bool replace_ = false;                      // the destination holds an older result set
};

// Empty when `path` may be a result folder (the checks of Open() without creating anything).
std::string CheckResultFolder(const std::string& path, bool overwrite, const std::string& flag);

// An input or output of a command, with the option that named it.
struct NamedPath {
  std::string flag;
  std::string path;
};
// Empty when no output is the same file as an input (same device and inode, so hard links and
// other spellings count) and no input lies inside an output folder; otherwise a message naming
// both, e.g. "--out r.yaml is the same file as --logs r.yaml; riskplan does not overwrite its
// inputs". Outputs that do not exist yet cannot be an input.
std::string CheckOutputsAreNotInputs(const std::vector<NamedPath>& outputs,
                                     const std::vector<NamedPath>& inputs);

}  // namespace riskplan
