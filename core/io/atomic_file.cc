#include "riskplan/core/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "riskplan/core/io/temporaries.h"

namespace riskplan {
namespace {

std::string Reason(int err) { return err != 0 ? std::strerror(err) : "unknown error"; }

const char* Kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string CheckReplaceableFile(const std::string& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) return "";  // absent (or unreachable: Open reports it)
  if (S_ISLNK(st.st_mode)) {
    return path +
           ": is a symbolic link; riskplan does not replace or follow links (name the file it "
           "points to)";
  }
  if (!S_ISREG(st.st_mode)) {
    return path + ": is " + Kind(st.st_mode) + "; riskplan writes only regular files";
  }
  return "";
}

bool AtomicFileWriter::Open(const std::string& path, std::string* error) {
  Abandon();
  if (std::string problem = CheckReplaceableFile(path); !problem.empty()) {
    if (error) *error = problem;
    return false;
  }
  static std::atomic<unsigned> counter{0};
  // O_EXCL reserves a name no other writer (thread or process) holds; mode 0666 lets the umask
  // decide the permissions, as for any file the program creates.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string temp =
        path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      if (errno == EEXIST) continue;
      if (error) *error = path + ": cannot create " + temp + ": " + Reason(errno);
      return false;
    }
    ::close(fd);
    if (!RegisterTemporary(temp)) {
      std::remove(temp.c_str());
      if (error) *error = path + ": too many temporary files open at once";
      return false;
    }
    out_.open(temp, std::ios::binary | std::ios::trunc);
    if (!out_) {
      const int err = errno;
      std::remove(temp.c_str());
      UnregisterTemporary(temp);
      if (error) *error = path + ": cannot open " + temp + ": " + Reason(err);
      return false;
    }
    path_ = path;
    temp_path_ = temp;
    finished_ = false;
    return true;
  }
  if (error) *error = path + ": cannot find a free temporary name";
  return false;
}

bool AtomicFileWriter::Finish(std::string* error) {
  if (temp_path_.empty()) {
    if (error) *error = path_ + ": nothing to commit (not open)";
    return false;
  }
  if (finished_) return true;
  errno = 0;
  out_.flush();
  const bool written = static_cast<bool>(out_);
  const int write_err = errno;
  out_.close();
  if (!written || out_.fail()) {
    if (error) *error = path_ + ": write failed: " + Reason(write_err);
    Abandon();
    return false;
  }
  // Data on disk before the rename, so a crash cannot leave `path` naming an empty file.
  const int fd = ::open(temp_path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    if (error) *error = path_ + ": write failed: " + Reason(err);
    Abandon();
    return false;
  }
  ::close(fd);
  finished_ = true;
  return true;
}

bool AtomicFileWriter::Publish(std::string* error) {
  // Checked again: something may have been put at `path` while the file was written.
  if (std::string problem = CheckReplaceableFile(path_); !problem.empty()) {
    if (error) *error = problem;
    Abandon();
    return false;
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    if (error) *error = path_ + ": cannot rename " + temp_path_ + " over it: " + Reason(errno);
    Abandon();
    return false;
  }
  UnregisterTemporary(temp_path_);
  temp_path_.clear();
  return true;
}

bool AtomicFileWriter::Commit(std::string* error) { return Finish(error) && Publish(error); }

bool AtomicFileWriter::CommitAll(std::initializer_list<AtomicFileWriter*> writers,
                                 std::string* error) {
  bool ok = true;
  for (AtomicFileWriter* w : writers) ok = ok && w->Finish(error);
  for (AtomicFileWriter* w : writers) ok = ok && w->Publish(error);
  if (!ok) {
    for (AtomicFileWriter* w : writers) w->Abandon();
  }
  return ok;
}

void AtomicFileWriter::Abandon() {
  if (out_.is_open()) out_.close();
  if (!temp_path_.empty()) {
    std::remove(temp_path_.c_str());
    UnregisterTemporary(temp_path_);
    temp_path_.clear();
  }
  finished_ = false;
}

bool WriteFileAtomically(const std::string& path, const std::string& contents, std::string* error) {
  AtomicFileWriter writer;
  if (!writer.Open(path, error)) return false;
  writer.stream().write(contents.data(), static_cast<std::streamsize>(contents.size()));
  return writer.Commit(error);
}

}  // namespace riskplan
