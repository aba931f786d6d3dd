#pragma once
// Output that is either standard output (path "" or "-") or a file that
// appears at its path only when complete: written under a temporary name,
// renamed by commit(), removed if the writer is destroyed first.
#include <cstdio>
#include <string>

namespace micro3d {

class OutputFile {
 public:
  explicit OutputFile(const std::string& path);  // throws InputError if it cannot be created
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(const std::string& text);
  void commit();

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
  bool is_stdout_ = false;
};

}  // namespace micro3d
