#include "AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace partaware
{
namespace
{

std::runtime_error Failure(const std::string& path, const std::string& what, int error)
{
  return std::runtime_error(path + ": " + what + " (" + std::strerror(error) + ")");
}

/// Creates a new file next to `path` with a name no other writer uses; returns its name.
std::string CreateTemporary(const std::string& path)
{
  static std::atomic<unsigned> counter{ 0 };
  const std::filesystem::path target(path);
  const std::string base = target.filename().string();
  for (int attempt = 0; attempt < 100; ++attempt)
  {
    const std::string name = (target.parent_path() /
      ("." + base + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++)))
                               .string();
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0)
    {
      ::close(fd);
      return name;
    }
    if (errno != EEXIST)
    {
      break;
    }
  }
  throw Failure(path, "cannot create a temporary file in its folder", errno);
}

/// Flushes the file's data to disk.
bool Sync(const std::string& name)
{
  const int fd = ::open(name.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
  {
    return false;
  }
  const bool synced = ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  errno = error;
  return synced;
}

} // namespace

void WriteFileAtomically(
  const std::string& path, const std::function<void(const std::string& temporaryPath)>& write)
{
  const std::string temporary = CreateTemporary(path);
  try
  {
    write(temporary);
    if (!Sync(temporary))
    {
      throw Failure(path, "cannot write", errno);
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0)
    {
      throw Failure(path, "cannot replace the file", errno);
    }
  }
  catch (...)
  {
    ::unlink(temporary.c_str());
    throw;
  }
}

void WriteFileAtomically(const std::string& path, std::string_view contents)
{
  WriteFileAtomically(path, [&](const std::string& temporary) {
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0)
    {
      throw Failure(path, "cannot write", errno);
    }
    std::size_t done = 0;
    while (done < contents.size())
    {
      const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
      if (n < 0 && errno == EINTR)
      {
        continue;
      }
      if (n <= 0)
      {
        const int error = n < 0 ? errno : EIO;
        ::close(fd);
        throw Failure(path, "cannot write", error);
      }
      done += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0)
    {
      throw Failure(path, "cannot write", errno);
    }
  });
}

} // namespace partaware
