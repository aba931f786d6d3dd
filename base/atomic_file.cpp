#include "base/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace micro3d {
namespace {

std::string temporary_name(const std::string& path, std::string_view extension) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1)) +
         std::string(extension);
}

}  // namespace

AtomicFile::AtomicFile(std::string path, std::string_view keep_extension)
    : path_(std::move(path)), temporary_(temporary_name(path_, keep_extension)) {
  const int fd = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw IoError(path_ + ": cannot create: " + std::strerror(errno));
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    const int e = errno;
    ::close(fd);
    ::unlink(temporary_.c_str());
    throw IoError(path_ + ": cannot create: " + std::strerror(e));
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (file_) std::fclose(file_);
  ::unlink(temporary_.c_str());
}

void AtomicFile::release_stream() {
  if (!file_) return;
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) fail("cannot write", errno);
}

void AtomicFile::fail(const std::string& what, int error) {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  ::unlink(temporary_.c_str());
  committed_ = true;  // nothing left to remove
  throw IoError(path_ + ": " + what + ": " + std::strerror(error));
}

void AtomicFile::write(std::string_view bytes) {
  if (!file_) throw IoError(path_ + ": written after its stream was released");
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    fail("cannot write", errno);
}

void AtomicFile::commit() {
  if (file_) {
    if (std::fflush(file_) != 0 || ::fsync(::fileno(file_)) != 0) fail("cannot write", errno);
    const bool closed = std::fclose(file_) == 0;
    file_ = nullptr;
    if (!closed) fail("cannot write", errno);
  } else {
    // Written by name by another library: fsync it through a new descriptor.
    const int fd = ::open(temporary_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail("cannot write", errno);
    const bool synced = ::fsync(fd) == 0;
    const int e = errno;
    ::close(fd);
    if (!synced) fail("cannot write", e);
  }
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
    fail("cannot move the finished file into place", errno);
  committed_ = true;
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  AtomicFile file(path);
  file.write(bytes);
  file.commit();
}

}  // namespace micro3d
