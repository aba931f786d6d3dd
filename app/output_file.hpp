#pragma once
// Output that is either standard output (path "" or "-") or base's
// AtomicFile: it appears at its path only when complete (commit()), and is
// removed if the writer is destroyed first.
#include <cstdio>
#include <memory>
#include <string>

#include "base/atomic_file.hpp"

namespace micro3d {

class OutputFile {
 public:
  // Throws InputError for a path that cannot be a file, IoError if the file
  // cannot be created.
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(const std::string& text);
  void commit();

 private:
  std::unique_ptr<AtomicFile> file_;  // null: standard output
};

}  // namespace micro3d
