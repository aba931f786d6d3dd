#pragma once
// The timing record of an experiment, DIR/stats/stages.json (its format in
// docs/EXPERIMENT.md, "Where the time goes"): for every invocation, each
// stage's wall seconds and what its work did (experiment/stage.hpp), or that
// it was skipped as done; and per stage, the sums over the invocations that
// ran it. Both experiments keep one; a resumed run appends its invocation.
// The file is rewritten atomically after every stage from the first that
// runs, so a killed invocation loses only the stage it was in, and one that
// finds every stage done writes nothing.
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiment/stage.hpp"

namespace micro3d {

enum class StageStatus {
  kRan,      // its work ran to the end
  kDone,     // skipped: its outputs were up to date
  kStopped,  // its work threw (interrupted, failed): what it did until then
};
inline constexpr EnumNames<StageStatus, 3> kStageStatusNames{{
    {StageStatus::kRan, "ran"},
    {StageStatus::kDone, "done"},
    {StageStatus::kStopped, "stopped"},
}};

// One stage in one invocation.
struct StageRecord {
  std::string name;
  StageKind kind = StageKind::kFiles;
  StageStatus status = StageStatus::kDone;
  double seconds = 0;  // wall seconds of its work (0 when done)
  // CPU seconds of the process and of the programs it waited for (the
  // renderer) over the same span: seconds x cores in use. Absent in files
  // of a micro3d older than the key.
  std::optional<double> cpu_seconds;
  StageWork work;
};

struct StageInvocation {
  double seconds = 0;  // wall seconds from its start to its last stage's end
  std::vector<StageRecord> stages;
};

// A stage over every invocation: the sums of the ones that ran it.
struct StageTotal {
  std::string name;
  StageKind kind = StageKind::kFiles;
  int ran = 0;  // invocations that ran it (ran or stopped)
  double seconds = 0;
  std::optional<double> cpu_seconds;  // absent when any run of it lacks it
  StageWork work;
};

std::vector<StageTotal> stage_totals(const std::vector<StageInvocation>& invocations);

// The file's text and back; reading throws InputError naming `file` and the key.
std::string stage_log_json(const std::vector<StageInvocation>& invocations);
std::vector<StageInvocation> read_stage_log(const std::filesystem::path& file);

// "kind  ran done  seconds  playing  cores  work" rows, one a kind with a
// stage in `invocation`, and a total row: the table printed at the end of a run.
std::string stage_table(const StageInvocation& invocation);

class StageLog {
 public:
  // Called with each stage's record as it is made (ran, done or stopped),
  // e.g. a sweep's progress line for the cell it is running.
  using Observer = std::function<void(const StageRecord&)>;

  // Reads DIR/stats/stages.json if there is one (created at the first stage).
  StageLog(const std::filesystem::path& dir, std::chrono::steady_clock::time_point start,
           Observer observer = {});

  // Runs `stage` unless it is done (experiment/stage.hpp's rule), records it
  // and rewrites the file. True if it ran. A stage whose work throws is
  // recorded as stopped, then the exception goes on.
  bool run(const Stage& stage);
  // Each in turn; returns how many were done (skipped).
  int run_all(const std::vector<Stage>& stages);

  const StageInvocation& invocation() const { return now_; }
  // The wall seconds of the invocations before this one, as the file had
  // them when this one began.
  double earlier_seconds() const;
  // The file's name, then stage_table(invocation()), a line at a time.
  void say_table(const std::function<void(const std::string&)>& say) const;
  const std::filesystem::path& file() const { return file_; }

 private:
  void record(StageRecord r);

  std::filesystem::path file_;
  std::chrono::steady_clock::time_point start_;
  Observer observer_;
  std::vector<StageInvocation> before_;
  StageInvocation now_;
};

}  // namespace micro3d
