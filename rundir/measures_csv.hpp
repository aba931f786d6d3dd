#pragma once
// The one writer and reader of a co-evolution run's progress measures
// (docs/COEVOLUTION.md, "Progress measures"): ciao.csv, every champion of
// side 0 against every champion of side 1 (Cliff and Miller's CIAO data,
// of which the master tournament is the row and column summary), and
// master_tournament.csv (Nolfi and Floreano). report/ draws the figures with the
// code that wrote them.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "nsga2/coevolution_records.hpp"

namespace micro3d {

// generation0,id0,generation1,id1,NAME_0...,NAME_1...,margin,winner
std::string ciao_csv(const std::vector<ChampionGame>& games, const std::vector<std::string>& names);
// Throws InputError "FILE:LINE: ..." for a malformed file.
std::vector<ChampionGame> read_ciao_csv(const std::string& path,
                                        const std::vector<std::string>& names);

// side,generation,id,wins,draws,losses,score,mean_NAME...
std::string master_tournament_csv(const std::vector<MasterScore>& scores,
                                  const std::vector<std::string>& names);
std::vector<MasterScore> read_master_tournament_csv(const std::string& path,
                                                    const std::vector<std::string>& names);

}  // namespace micro3d
