#include "riskplan/core/io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "riskplan/core/memory_budget.h"

namespace riskplan {

bool ReadInputFile(const std::string& path, std::string* text, std::string* error) {
  auto fail = [&](const std::string& message) {
    if (error) *error = path + ": " + message;
    return false;
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return fail(std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    return fail(std::string("cannot open: ") + std::strerror(err));
  }
  const char* kind = S_ISDIR(st.st_mode)    ? "a folder"
                     : S_ISCHR(st.st_mode)  ? "a character device"
                     : S_ISBLK(st.st_mode)  ? "a block device"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                                            : nullptr;
  if (kind != nullptr) {
    ::close(fd);
    if (S_ISDIR(st.st_mode)) return fail("cannot open: Is a directory");
    return fail(std::string("is ") + kind + ", not a file to read");
  }
  const bool regular = S_ISREG(st.st_mode);
  double limit = std::min(MemoryBudgetInBytes(), kMaxPipeInputBytes);
  if (regular) {
    if (const std::string over = CheckMemoryBudget(static_cast<double>(st.st_size), "reading it");
        !over.empty()) {
      ::close(fd);
      return fail(over);
    }
    limit = static_cast<double>(st.st_size) + 1;  // a file that grows is read to its size + 1
  }
  text->clear();
  if (regular) text->reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      return fail(std::string("read error: ") + std::strerror(err));
    }
    if (n == 0) break;
    text->append(buffer, static_cast<std::size_t>(n));
    if (!regular && static_cast<double>(text->size()) > limit) {
      ::close(fd);
      text->clear();
      return fail("more than " + FormatBytes(limit) + " from a pipe; save it to a file first");
    }
  }
  ::close(fd);
  return true;
}

}  // namespace riskplan
