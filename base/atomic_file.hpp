#pragma once
// Output files that appear complete or not at all. A file is written under a
// temporary name beside its final path (created with O_EXCL, so two writers
// never share one), flushed and fsync'ed, then renamed into place; a writer
// destroyed before commit() removes its temporary. The one writer of every
// output file of micro3d (run files, replays, figures, videos, reports).
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace micro3d {

// An output that could not be written (I/O, not the user's input): exit 1.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicFile {
 public:
  // The temporary is PATH.tmp.PID.N plus `keep_extension` (e.g. ".mp4"), for
  // writers that go by a file's extension. Throws IoError if it cannot be
  // created.
  explicit AtomicFile(std::string path, std::string_view keep_extension = {});
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return temporary_; }
  // The open temporary; nullptr after release_stream().
  std::FILE* stream() const { return file_; }
  // Closes the stream so that another library can write the temporary by
  // name (libavformat); commit() then fsyncs what it wrote.
  void release_stream();

  void write(std::string_view bytes);  // throws IoError
  // Flushes, fsyncs, closes and renames into place; throws IoError (the
  // temporary is removed).
  void commit();

 private:
  void fail(const std::string& what, int error);

  std::string path_, temporary_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// A whole file at once: AtomicFile, write, commit.
void write_file_atomically(const std::string& path, std::string_view bytes);

// Throws InputError unless a file can be created at `path` (its directory
// exists and is writable, and no folder is in the way): checked before long
// work starts, so a typo in an output path costs nothing.
void require_writable_location(const std::string& path);

// Whether `name` (a file name, no directory) is an AtomicFile temporary:
// NAME.tmp.PID.N, with or without a kept extension.
bool is_temporary_name(std::string_view name);

// Removes the temporaries that writers killed before commit() left anywhere
// under `dir` (a SIGKILL gives no destructor a chance: mpirun ends a job so
// a second after Ctrl-C), and returns how many. Only for a directory about
// to be written again by its one writer, e.g. a run being resumed.
int remove_abandoned_temporaries(const std::string& dir);

}  // namespace micro3d
