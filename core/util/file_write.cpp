#include "core/util/file_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace automode {

namespace {
Error failed(const std::string& path, const std::string& tmp, int fd, int err) {
  if (fd >= 0) ::close(fd);
  std::remove(tmp.c_str());
  return Error{path + ": cannot write: " + std::strerror(err)};
}
}  // namespace

Expected<bool> write_file_atomically(const std::string& path, std::string_view content) {
  // the pid keeps two processes writing the same file (two ranks, a resumed run) apart
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Error{path + ": cannot write: " + std::strerror(errno)};
  for (size_t done = 0; done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return failed(path, tmp, fd, n < 0 ? errno : ENOSPC);
    done += static_cast<size_t>(n);
  }
  // a full disk can surface only when the data reach it
  if (::fdatasync(fd) != 0 && errno != EINVAL) return failed(path, tmp, fd, errno);
  if (::close(fd) != 0) return failed(path, tmp, -1, errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    return Error{path + ": cannot replace: " + std::strerror(err)};
  }
  return true;
}

Expected<bool> ensure_directory(const std::string& dir) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return true;
  std::filesystem::create_directories(dir, ec);
  if (std::filesystem::is_directory(dir, ec)) return true;
  return Error{dir + ": cannot create the directory: " + (ec ? ec.message() : "a file of that name is in the way")};
}

}  // namespace automode
