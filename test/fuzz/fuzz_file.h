#pragma once
// The loaders under test take a path (YAML::LoadFile): each input goes into one in-memory file
// (memfd), opened by the loader through /proc/self/fd, so nothing touches the disk.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace rta_fuzz
{
class FuzzFile
{
public:
  FuzzFile() : fd_(memfd_create("rta_fuzz", 0))
  {
    if (fd_ < 0)
      std::abort();
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  FuzzFile(const FuzzFile&) = delete;
  FuzzFile& operator=(const FuzzFile&) = delete;
  ~FuzzFile() { close(fd_); }

  /// Replace the file's content; returns its path.
  const std::string& write(const std::uint8_t* data, std::size_t size)
  {
    if (ftruncate(fd_, 0) != 0 || (size > 0 && pwrite(fd_, data, size, 0) != static_cast<ssize_t>(size)))
      std::abort();
    return path_;
  }

private:
  int fd_;
  std::string path_;
};

/// One file per process: libFuzzer runs the inputs one after another.
inline FuzzFile& fuzzFile()
{
  static FuzzFile file;
  return file;
}
}  // namespace rta_fuzz
