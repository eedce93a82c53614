#include "planners/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace riskplan {
namespace {

std::string Reason(int err) { return err != 0 ? std::strerror(err) : "unknown error"; }

}  // namespace

bool AtomicFileWriter::Open(const std::string& path, std::string* error) {
  Abandon();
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
    out_.open(temp, std::ios::binary | std::ios::trunc);
    if (!out_) {
      const int err = errno;
      std::remove(temp.c_str());
      if (error) *error = path + ": cannot open " + temp + ": " + Reason(err);
      return false;
    }
    path_ = path;
    temp_path_ = temp;
    return true;
  }
  if (error) *error = path + ": cannot find a free temporary name";
  return false;
}

bool AtomicFileWriter::Commit(std::string* error) {
  if (temp_path_.empty()) {
    if (error) *error = path_ + ": nothing to commit (not open)";
    return false;
  }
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
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    if (error) *error = path_ + ": cannot rename " + temp_path_ + " over it: " + Reason(errno);
    Abandon();
    return false;
  }
  temp_path_.clear();
  return true;
}

void AtomicFileWriter::Abandon() {
  if (out_.is_open()) out_.close();
  if (!temp_path_.empty()) {
    std::remove(temp_path_.c_str());
    temp_path_.clear();
  }
}

}  // namespace riskplan
