#include "app/output_file.hpp"

#include <cerrno>
#include <cstring>

#include "app/cli_support.hpp"

namespace micro3d {

OutputFile::OutputFile(const std::string& path) {
  if (path.empty() || path == "-") return;
  require_writable_location(path);  // bad input: a missing folder, a folder named as the file
  file_ = std::make_unique<AtomicFile>(path);
}

OutputFile::~OutputFile() = default;

void OutputFile::write(const std::string& text) {
  if (file_) {
    file_->write(text);
  } else if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size()) {
    throw IoError(std::string("standard output: cannot write: ") + std::strerror(errno));
  }
}

void OutputFile::commit() {
  if (file_) {
    file_->commit();
  } else {
    std::fflush(stdout);
  }
}

}  // namespace micro3d
