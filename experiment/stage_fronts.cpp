#include "experiment/stage_fronts.hpp"

#include "base/atomic_file.hpp"
#include "rundir/run_directory.hpp"

namespace micro3d {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kObjectives = {"damage_done", "survival"};

std::vector<Individual> rank0(const fs::path& run, int generation) {
  std::vector<Individual> out;
  for (auto& ind : read_front(run / generation_file_name(generation)))
    if (ind.rank == 0) out.push_back(std::move(ind));
  return out;
}

}  // namespace

std::vector<Individual> read_front(const fs::path& csv) {
  return read_population_csv(csv.string(), kObjectives);
}

Unions read_unions(const std::vector<fs::path>& runs, int last) {
  Unions u;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    for (auto& i : rank0(runs[k], 0)) u.u0.push_back(i);
    for (auto& i : rank0(runs[k], last)) {
      u.ulast.push_back(i);
      u.ulast_seed.push_back(static_cast<int>(k) + 1);
    }
  }
  u.p0 = nondominated_set(u.u0);
  u.plast = nondominated_set(u.ulast);
  return u;
}

int seed_of(const Unions& u, const Individual& m) {
  for (std::size_t k = 0; k < u.ulast.size(); ++k)
    if (u.ulast[k].objectives == m.objectives) return u.ulast_seed[k];
  return 0;
}

Stage fronts_stage(const fs::path& out, const std::vector<fs::path>& runs, int last) {
  Stage s{StageKind::kFiles, "fronts", {}, {}, {}};
  for (const fs::path& run : runs)
    for (int g : {0, last}) s.inputs.push_back(run / generation_file_name(g));
  const fs::path fronts = out / "fronts";
  for (const char* f : {"U0.csv", "Ulast.csv", "P0.csv", "Plast.csv"})
    s.outputs.push_back(fronts / f);
  s.work = [runs, last, fronts](StageWork&) {
    const Unions u = read_unions(runs, last);
    write_file_atomically((fronts / "U0.csv").string(), population_csv(u.u0, kObjectives));
    write_file_atomically((fronts / "Ulast.csv").string(), population_csv(u.ulast, kObjectives));
    write_file_atomically((fronts / "P0.csv").string(), population_csv(u.p0, kObjectives));
    write_file_atomically((fronts / "Plast.csv").string(), population_csv(u.plast, kObjectives));
  };
  return s;
}

}  // namespace micro3d
