#include "base/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "base/input_error.hpp"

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

bool is_temporary_name(std::string_view name) {
  // ".tmp." then the PID's digits, a dot and the counter's digits, then
  // nothing or a kept extension (".mp4").
  for (std::size_t at = name.find(".tmp."); at != std::string_view::npos;
       at = name.find(".tmp.", at + 1)) {
    std::size_t i = at + 5;
    const auto digits = [&] {
      const std::size_t from = i;
      while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
      return i > from;
    };
    if (at == 0 || !digits() || i >= name.size() || name[i] != '.') continue;
    ++i;
    if (!digits()) continue;
    if (i == name.size() || (name[i] == '.' && name.find('.', i + 1) == std::string_view::npos))
      return true;
  }
  return false;
}

int remove_abandoned_temporaries(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> found;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && is_temporary_name(it->path().filename().string()))
      found.push_back(it->path());
  int removed = 0;
  for (const fs::path& p : found) removed += fs::remove(p, ec) ? 1 : 0;
  return removed;
}

void require_writable_location(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(path + ": the directory " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(path + ": the directory " + dir.string() + " is not writable");
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder, not a file");
}

}  // namespace micro3d
