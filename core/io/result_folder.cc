#include "riskplan/core/io/result_folder.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "riskplan/core/io/atomic_file.h"
#include "riskplan/core/io/temporaries.h"

namespace riskplan {
namespace fs = std::filesystem;
namespace {

std::string Reason(int err) { return err != 0 ? std::strerror(err) : "unknown error"; }

bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

bool HasMarker(const std::string& dir) {
  struct stat st {};
  return ::lstat((fs::path(dir) / kResultFolderMarker).c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool IsEmptyFolder(const std::string& dir) {
  std::error_code ec;
  return fs::is_empty(dir, ec) && !ec;
}

// `inner` is `outer` or lies below it (both canonical).
bool Within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

void SyncFolder(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

std::string CheckResultFolder(const std::string& path, bool overwrite, const std::string& flag) {
  const std::string name = flag + " " + path;
  if (path.empty()) return flag + ": needs a folder name";
  const fs::path lexical = fs::path(path).lexically_normal();
  const std::string last = fs::path(path).filename().string();
  if (last == "." || last == ".." || lexical == "." || lexical == "..") {
    return name +
           ": names the current folder or a parent of it; riskplan writes results only into "
           "a folder of their own";
  }
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (!ec) {
    if (target == target.root_path())
      return name + ": is the root folder; choose a folder of its own";
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
      std::error_code hec;
      if (fs::weakly_canonical(home, hec) == target && !hec) {
        return name + ": is the home folder; choose a folder of its own";
      }
    }
    std::error_code cec;
    const fs::path cwd = fs::current_path(cec);
    if (!cec && Within(cwd, target)) {
      return name + ": is the working folder or one of its parents; choose a folder of its own";
    }
  }
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return "";
    return name + ": " + Reason(errno);
  }
  if (S_ISLNK(st.st_mode)) {
    return name +
           ": is a symbolic link; riskplan does not replace or follow it (name the folder itself)";
  }
  if (!S_ISDIR(st.st_mode)) {
    return name + ": exists and is not a folder; riskplan does not replace it";
  }
  if (HasMarker(path)) {
    if (!overwrite) {
      return name + ": already holds results (" + kResultFolderMarker +
             "); choose another folder or pass --overwrite to replace them";
    }
    return "";
  }
  if (!IsEmptyFolder(path)) {
    return name + ": holds files riskplan did not write (no " + kResultFolderMarker +
           "); riskplan replaces only result folders it made, even with --overwrite: choose an "
           "empty or new folder";
  }
  return "";
}

bool ResultFolder::Open(const std::string& path, bool overwrite, const std::string& flag,
                        std::string* error) {
  Abandon();
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    Abandon();
    return false;
  };
  if (std::string problem = CheckResultFolder(path, overwrite, flag); !problem.empty()) {
    return fail(problem);
  }
  path_ = path;
  replace_ = HasMarker(path);
  // Parents that do not exist yet are made (and removed again if nothing is committed).
  fs::path parent = fs::absolute(fs::path(path)).lexically_normal().parent_path();
  std::vector<fs::path> missing;
  for (fs::path p = parent; !p.empty() && !fs::exists(p); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.root_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) != 0 && errno != EEXIST) {
      return fail(flag + " " + path + ": cannot create " + it->string() + ": " + Reason(errno));
    }
    created_parents_.insert(created_parents_.begin(), it->string());
  }
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string temp = (fs::path(path).lexically_normal().string()) + ".tmp." +
                       std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
    if (::mkdir(temp.c_str(), 0777) != 0) {
      if (errno == EEXIST) continue;
      return fail(flag + " " + path + ": cannot create " + temp + ": " + Reason(errno));
    }
    if (!RegisterTemporary(temp)) {
      ::rmdir(temp.c_str());
      return fail(flag + " " + path + ": too many temporaries open at once");
    }
    temp_path_ = std::move(temp);
    return true;
  }
  return fail(flag + " " + path + ": cannot find a free temporary name");
}

std::string ResultFolder::FinalName(const std::string& temp_file) const {
  if (!temp_path_.empty() && temp_file.rfind(temp_path_, 0) == 0) {
    return path_ + temp_file.substr(temp_path_.size());
  }
  return temp_file;
}

bool ResultFolder::Commit(std::string* error) {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    Abandon();
    return false;
  };
  if (temp_path_.empty()) return fail(path_ + ": nothing to commit (not open)");
  std::string problem;
  if (!WriteFileAtomically((fs::path(temp_path_) / kResultFolderMarker).string(),
                           "riskplan result folder: `--overwrite` may replace this folder as a "
                           "whole.\n",
                           &problem)) {
    return fail(problem);
  }
  SyncFolder(temp_path_);
  // The destination is checked again: it may have changed while the results were computed.
  struct stat st {};
  const bool exists = ::lstat(path_.c_str(), &st) == 0;
  if (exists && (!S_ISDIR(st.st_mode) || (!HasMarker(path_) && !IsEmptyFolder(path_)) ||
                 (HasMarker(path_) && !replace_))) {
    return fail(path_ +
                ": changed while the results were computed; nothing replaced (the new "
                "results were discarded)");
  }
  if (!exists || !HasMarker(path_)) {
    if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
      return fail(path_ + ": cannot rename " + temp_path_ + " into place: " + Reason(errno));
    }
  } else if (::renameat2(AT_FDCWD, temp_path_.c_str(), AT_FDCWD, path_.c_str(), RENAME_EXCHANGE) ==
             0) {
    // temp_path_ now holds the old set; removed below.
  } else if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) {
    const std::string aside = path_ + ".old." + std::to_string(::getpid());
    if (std::rename(path_.c_str(), aside.c_str()) != 0) {
      return fail(path_ + ": cannot move the old results aside: " + Reason(errno));
    }
    if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
      const int err = errno;
      std::rename(aside.c_str(), path_.c_str());
      return fail(path_ + ": cannot rename " + temp_path_ + " into place: " + Reason(err));
    }
    UnregisterTemporary(temp_path_);
    temp_path_ = aside;
    RegisterTemporary(temp_path_);
  } else {
    return fail(path_ + ": cannot exchange the old results for the new: " + Reason(errno));
  }
  SyncFolder(fs::absolute(fs::path(path_)).lexically_normal().parent_path().string());
  if (exists && HasMarker(temp_path_)) {
    std::error_code ec;
    fs::remove_all(temp_path_, ec);
  } else if (exists) {
    ::rmdir(temp_path_.c_str());  // the exchanged empty folder
  }
  UnregisterTemporary(temp_path_);
  temp_path_.clear();
  created_parents_.clear();
  return true;
}

void ResultFolder::Abandon() {
  if (!temp_path_.empty()) {
    std::error_code ec;
    fs::remove_all(temp_path_, ec);
    UnregisterTemporary(temp_path_);
    temp_path_.clear();
  }
  for (const std::string& p : created_parents_) ::rmdir(p.c_str());  // only if still empty
  created_parents_.clear();
}

std::string CheckOutputsAreNotInputs(const std::vector<NamedPath>& outputs,
                                     const std::vector<NamedPath>& inputs) {
  for (const NamedPath& out : outputs) {
    if (out.path.empty() || out.path == "-") continue;
    struct stat so {};
    if (::stat(out.path.c_str(), &so) != 0) continue;
    for (const NamedPath& in : inputs) {
      if (in.path.empty() || in.path == "-") continue;
      if (SameFile(out.path, in.path)) {
        return out.flag + " " + out.path + " is the same file as " + in.flag + " " + in.path +
               "; riskplan does not overwrite its inputs";
      }
      if (S_ISDIR(so.st_mode)) {
        std::error_code e1, e2;
        const fs::path o = fs::canonical(out.path, e1);
        const fs::path i = fs::weakly_canonical(in.path, e2);
        if (!e1 && !e2 && Within(i, o)) {
          return in.flag + " " + in.path + " lies inside the output folder " + out.flag + " " +
                 out.path + ", which would be replaced; riskplan does not overwrite its inputs";
        }
      }
    }
  }
  return "";
}

}  // namespace riskplan
