// SPDX-License-Identifier: BSD-3-Clause
#include "garment/atomic_file.hpp"

#include "garment/errors.hpp"

#include <atomic>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace nt {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& step, int error) {
  throw FileError("cannot write " + path.string() + ": " + step + ": " + std::strerror(error));
}

// A name no other writer (thread or process) uses at the same time.
std::filesystem::path temporary_name(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  const std::string name =
      "." + path.filename().string() + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  return path.parent_path() / name;
}

// Returns 0 or the errno of the failed write.
int write_all(int fd, const std::string& content) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return 0;
}

// Makes the rename itself durable; a folder that cannot be opened (or synced) is
// not an error of the write.
void sync_folder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  if (path.filename().empty()) throw FileError("cannot write '" + path.string() + "': not a file name");
  const std::filesystem::path temporary = temporary_name(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int error = errno;
    fail(path, "cannot create temporary file " + temporary.string(), error);
  }

  std::string step = "writing " + temporary.string();
  int error = write_all(fd, content);
  if (::close(fd) != 0 && error == 0) {
    error = errno;
    step = "closing " + temporary.string();
  }
  if (error != 0) {
    ::unlink(temporary.c_str());
    fail(path, step, error);
  }
  commit_file_atomic(temporary, path);  // flushed to disk, then renamed
}

std::filesystem::path temporary_path_for(const std::filesystem::path& path) { return temporary_name(path); }

void commit_file_atomic(const std::filesystem::path& temporary, const std::filesystem::path& path) {
  std::string step = "flushing " + temporary.string();
  int error = 0;
  const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = errno;
  } else {
    if (::fsync(fd) != 0) error = errno;
    if (::close(fd) != 0 && error == 0) error = errno;
  }
  if (error == 0 && std::rename(temporary.c_str(), path.c_str()) != 0) {
    error = errno;
    step = "renaming " + temporary.string() + " over it";
  }
  if (error != 0) {
    ::unlink(temporary.c_str());
    fail(path, step, error);
  }
  sync_folder(path.parent_path());
}

}  // namespace nt
