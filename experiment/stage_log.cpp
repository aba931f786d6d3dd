#include "experiment/stage_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include <sys/resource.h>

#include <nlohmann/json.hpp>

#include "base/atomic_file.hpp"
#include "base/input_error.hpp"
#include "rundir/run_files.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// User and system CPU seconds of this process and of the children it has
// waited for (micro3d-render runs as one): over a stage, its wall seconds
// times the cores it kept busy.
double cpu_seconds_now() {
  double sum = 0;
  for (const int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    if (::getrusage(who, &u) != 0) continue;
    for (const timeval& t : {u.ru_utime, u.ru_stime})
      sum += static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  }
  return sum;
}

// Seconds to the millisecond: the file is read by people too.
double rounded(double seconds) {
  return static_cast<double>(std::llround(seconds * 1000)) / 1000;
}

// The counts that are not zero, by name.
json work_json(const StageWork& w) {
  json counts = json::object();
  for (const auto& [work, name] : kWorkNames)
    if (w[work] != 0) counts[std::string(name)] = w[work];
  return counts;
}

json record_json(const StageRecord& r) {
  json j = {{"name", r.name},
            {"kind", name_of(kStageKindNames, r.kind)},
            {"status", name_of(kStageStatusNames, r.status)},
            {"seconds", rounded(r.seconds)}};
  if (r.cpu_seconds) j["cpu_seconds"] = rounded(*r.cpu_seconds);
  j["evaluation_seconds"] = rounded(r.work.evaluation_seconds);
  j["work"] = work_json(r.work);
  return j;
}

json total_json(const StageTotal& t) {
  json j = {{"name", t.name},
            {"kind", name_of(kStageKindNames, t.kind)},
            {"ran", t.ran},
            {"seconds", rounded(t.seconds)}};
  if (t.cpu_seconds) j["cpu_seconds"] = rounded(*t.cpu_seconds);
  j["evaluation_seconds"] = rounded(t.work.evaluation_seconds);
  j["work"] = work_json(t.work);
  return j;
}

// The CPU seconds of a sum: absent when any part's are.
void add_cpu(std::optional<double>& sum, const std::optional<double>& part) {
  sum = sum && part ? std::optional<double>(*sum + *part) : std::nullopt;
}

// "1.87": the cores a span kept busy on average; "-" when unknown or too
// short to say.
std::string cores_text(double seconds, const std::optional<double>& cpu) {
  if (!cpu || seconds < 0.05) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", *cpu / seconds);
  return text;
}

template <typename E, std::size_t N>
E enum_at(const json& j, const char* key, const EnumNames<E, N>& names) {
  const std::string name = j.at(key).get<std::string>();
  if (const auto value = value_named(names, name)) return *value;
  throw InputError(std::string("\"") + key + "\": '" + name + "' is none of " + name_list(names));
}

StageRecord record_from(const json& j) {
  StageRecord r;
  r.name = j.at("name").get<std::string>();
  r.kind = enum_at(j, "kind", kStageKindNames);
  r.status = enum_at(j, "status", kStageStatusNames);
  r.seconds = j.at("seconds").get<double>();
  if (j.contains("cpu_seconds")) r.cpu_seconds = j.at("cpu_seconds").get<double>();
  r.work.evaluation_seconds = j.at("evaluation_seconds").get<double>();
  for (const auto& [key, value] : j.at("work").items()) {
    const auto work = value_named(kWorkNames, key);
    if (!work) throw InputError("\"work\": '" + key + "' is none of " + name_list(kWorkNames));
    r.work[*work] = value.get<std::int64_t>();
  }
  return r;
}

std::string work_text(const StageWork& w) {
  std::string text;
  for (const auto& [work, name] : kWorkNames)
    if (w[work] != 0)
      text += (text.empty() ? "" : ", ") + std::string(name) + " " + std::to_string(w[work]);
  return text;
}

}  // namespace

std::vector<StageTotal> stage_totals(const std::vector<StageInvocation>& invocations) {
  std::vector<StageTotal> totals;
  for (const StageInvocation& inv : invocations)
    for (const StageRecord& r : inv.stages) {
      auto it = std::find_if(totals.begin(), totals.end(),
                             [&r](const StageTotal& t) { return t.name == r.name; });
      if (it == totals.end())
        it = totals.insert(totals.end(), StageTotal{r.name, r.kind, 0, 0, 0.0, {}});
      if (r.status == StageStatus::kDone) continue;
      ++it->ran;
      it->seconds += r.seconds;
      add_cpu(it->cpu_seconds, r.cpu_seconds);
      it->work += r.work;
    }
  return totals;
}

std::string stage_log_json(const std::vector<StageInvocation>& invocations) {
  json all = json::array();
  for (const StageInvocation& inv : invocations) {
    json stages = json::array();
    for (const StageRecord& r : inv.stages) stages.push_back(record_json(r));
    all.push_back({{"seconds", rounded(inv.seconds)}, {"stages", stages}});
  }
  json totals = json::array();
  for (const StageTotal& t : stage_totals(invocations)) totals.push_back(total_json(t));
  return json{{"invocations", all}, {"stages", totals}}.dump(1) + "\n";
}

std::vector<StageInvocation> read_stage_log(const fs::path& file) {
  std::vector<StageInvocation> out;
  try {
    const json doc = json::parse(read_file(file.string()));
    for (const json& inv : doc.at("invocations")) {
      StageInvocation i;
      i.seconds = inv.at("seconds").get<double>();
      for (const json& r : inv.at("stages")) i.stages.push_back(record_from(r));
      out.push_back(std::move(i));
    }
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": " + e.what() + "; remove the file to start it afresh");
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what() + "; remove the file to start it afresh");
  }
  return out;
}

std::string stage_table(const StageInvocation& invocation) {
  struct Row {
    StageKind kind;
    int ran = 0, done = 0;
    double seconds = 0;
    std::optional<double> cpu = 0.0;
    StageWork work;
  };
  std::vector<Row> rows;
  Row total{StageKind::kFiles, 0, 0, 0, 0.0, {}};
  for (const StageRecord& r : invocation.stages) {
    auto it =
        std::find_if(rows.begin(), rows.end(), [&r](const Row& x) { return x.kind == r.kind; });
    if (it == rows.end()) it = rows.insert(rows.end(), Row{r.kind, 0, 0, 0, 0.0, {}});
    for (Row* row : {&*it, &total}) {
      (r.status == StageStatus::kDone ? row->done : row->ran) += 1;
      row->seconds += r.seconds;
      if (r.status != StageStatus::kDone) add_cpu(row->cpu, r.cpu_seconds);
      row->work += r.work;
    }
  }
  char line[160];
  std::snprintf(line, sizeof line, "%-12s %4s %4s %9s %9s %5s  %s\n", "stages", "ran", "done",
                "seconds", "playing", "cores", "work");
  std::string table = line;
  auto add = [&](const std::string& name, const Row& row) {
    std::snprintf(line, sizeof line, "%-12s %4d %4d %9.1f %9.1f %5s  ", name.c_str(), row.ran,
                  row.done, row.seconds, row.work.evaluation_seconds,
                  cores_text(row.seconds, row.cpu).c_str());
    table += line + work_text(row.work) + "\n";
  };
  for (const Row& row : rows) add(std::string(name_of(kStageKindNames, row.kind)), row);
  add("all", total);
  std::snprintf(line, sizeof line, "(%.1f s in this invocation)\n", invocation.seconds);
  return table + line;
}

StageLog::StageLog(const fs::path& dir, std::chrono::steady_clock::time_point start,
                   Observer observer)
    : file_(dir / "stats" / "stages.json"), start_(start), observer_(std::move(observer)) {
  if (fs::exists(file_)) before_ = read_stage_log(file_);
}

void StageLog::record(StageRecord r) {
  if (observer_) observer_(r);
  now_.stages.push_back(std::move(r));
  now_.seconds = seconds_since(start_);
  // Until a stage runs, the invocation leaves no trace: a finished
  // directory run again stays exactly as it was.
  if (std::all_of(now_.stages.begin(), now_.stages.end(),
                  [](const StageRecord& x) { return x.status == StageStatus::kDone; }))
    return;
  std::vector<StageInvocation> all = before_;
  all.push_back(now_);
  fs::create_directories(file_.parent_path());
  write_file_atomically(file_.string(), stage_log_json(all));
}

double StageLog::earlier_seconds() const {
  double sum = 0;
  for (const StageInvocation& v : before_) sum += v.seconds;
  return sum;
}

bool StageLog::run(const Stage& stage) {
  StageRecord r{stage.name, stage.kind, StageStatus::kDone, 0, std::nullopt, {}};
  if (is_done(stage)) {
    record(std::move(r));
    return false;
  }
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds_now();
  try {
    stage.work(r.work);
  } catch (...) {
    r.status = StageStatus::kStopped;
    r.seconds = seconds_since(start);
    r.cpu_seconds = cpu_seconds_now() - cpu_start;
    const std::exception_ptr e = std::current_exception();
    record(std::move(r));
    std::rethrow_exception(e);
  }
  r.status = StageStatus::kRan;
  r.seconds = seconds_since(start);
  r.cpu_seconds = cpu_seconds_now() - cpu_start;
  record(std::move(r));
  return true;
}

void StageLog::say_table(const std::function<void(const std::string&)>& say) const {
  say("where the time went (" + file_.string() + "):");
  const std::string table = stage_table(now_);
  for (std::size_t at = 0; at < table.size();) {
    const std::size_t end = std::min(table.find('\n', at), table.size());
    say(table.substr(at, end - at));
    at = end + 1;
  }
}

int StageLog::run_all(const std::vector<Stage>& stages) {
  int done = 0;
  for (const Stage& s : stages) done += !run(s);
  return done;
}

}  // namespace micro3d
