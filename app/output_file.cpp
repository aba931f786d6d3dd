#include "app/output_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "app/cli_support.hpp"
#include "sim/input_error.hpp"

namespace micro3d {

OutputFile::OutputFile(const std::string& path) : path_(path) {
  if (path.empty() || path == "-") {
    is_stdout_ = true;
    file_ = stdout;
    return;
  }
  require_writable_location(path);
  tmp_ = path + ".tmp." + std::to_string(::getpid());
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (!file_) throw InputError(path + ": cannot create: " + std::strerror(errno));
}

OutputFile::~OutputFile() {
  if (!is_stdout_ && file_) {
    std::fclose(file_);
    std::remove(tmp_.c_str());
  }
}

void OutputFile::write(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size())
    throw std::runtime_error((is_stdout_ ? std::string("standard output") : tmp_) +
                             ": cannot write: " + std::strerror(errno));
}

void OutputFile::commit() {
  if (is_stdout_) {
    std::fflush(stdout);
    return;
  }
  const bool ok = std::fflush(file_) == 0 && ::fsync(::fileno(file_)) == 0;
  const int e = errno;
  std::fclose(file_);
  file_ = nullptr;
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const int r = ok ? errno : e;
    std::remove(tmp_.c_str());
    throw std::runtime_error(path_ + ": cannot write: " + std::strerror(r));
  }
}

}  // namespace micro3d
