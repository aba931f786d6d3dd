#include "rundir/run_lifecycle.hpp"

#include <filesystem>

#include "base/atomic_file.hpp"

namespace micro3d {

RunStart open_run_directory(const std::string& dir, bool resume,
                            const std::vector<std::string>& folders, const std::string& run_yaml) {
  namespace fs = std::filesystem;
  const fs::path root(dir);
  if (resume && fs::exists(root / "checkpoint.json")) {
    // A run killed mid-write (mpirun kills a second after Ctrl-C) left
    // temporaries beside the files it was replacing.
    remove_abandoned_temporaries(dir);
    return RunStart::kResumed;
  }
  fs::create_directories(root);
  for (const std::string& f : folders) fs::create_directories(root / f);
  write_file_atomically((root / "run.yaml").string(), run_yaml);
  return RunStart::kStarted;
}

}  // namespace micro3d
