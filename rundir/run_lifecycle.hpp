#pragma once
// The lifecycle every run directory goes through, for the evolution and the
// co-evolution drivers alike (rundir/evolution_run, rundir/coevolution_run):
//   create  DIR, its folders and DIR/run.yaml (what the run is made from),
//           before the first generation;
//   check   on resume, that DIR holds a run of this configuration: the
//           caller's, by micro/run_yaml.hpp's require_same_run_config, before
//           the driver runs (the driver knows no configuration);
//   resume  from DIR/checkpoint.json, after removing the temporaries a run
//           killed mid-write left;
//   finish  the last generation's files written, whatever stopped the run.
// The wall clock a run reports carries over its resumptions.
#include <chrono>
#include <string>
#include <vector>

namespace micro3d {

enum class RunStart { kStarted, kResumed };

// Resumes when `resume` and DIR/checkpoint.json exists (removing abandoned
// temporaries); otherwise creates DIR and each of `folders` inside it and
// writes `run_yaml` to DIR/run.yaml atomically.
RunStart open_run_directory(const std::string& dir, bool resume,
                            const std::vector<std::string>& folders, const std::string& run_yaml);

// Seconds since the run first started: those of the checkpoint resumed
// from, plus this process's.
class RunClock {
 public:
  void resume_at(double seconds) { before_ = seconds; }
  double elapsed() const {
    return before_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  }

 private:
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  double before_ = 0;
};

}  // namespace micro3d
