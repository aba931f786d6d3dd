#pragma once
// Stage 4 of `micro3d experiment coevolution`: replays and videos of seed
// 1's co-evolution run, on the scale's reel scenario (a training scenario,
// with the run's placement and tick limit):
//   - the arms race: generation g's player champion against generation g's
//     opponent champion, for g = 0, reel_every, 2 reel_every, ... and the
//     last, into DIR/replays/arms-race/ (with its index.json), rendered by
//     `micro3d-render reel` into DIR/videos/arms-race.mp4;
//   - the final player champion against the baseline FZealots, the one-sided
//     zealot run's member with the most damage done and the final opponent
//     champion, into DIR/replays/final/, side by side
//     (`micro3d-render compare`) in DIR/videos/compare-final.mp4;
//   - the same for the mixed run's final player champion against the
//     baseline mix, the one-sided mixed run's member with the most damage
//     done (driving the opponent's side, of the same composition) and the
//     final opponent champion, on the mixed run's first training scenario:
//     DIR/replays/mixed-final/, DIR/videos/compare-mixed.mp4.
// Every replay names its member (replay::Metadata::member: the run, a role
// saying whom it plays, the champion's id and objectives as scored in its
// generation, its place in that generation's front); both sides are
// chromosomes but the baseline, and each index.json names the member's side.
#include <functional>
#include <utility>
#include <vector>

#include "experiment/coevolution_context.hpp"
#include "experiment/stage.hpp"

namespace micro3d {

// The reel's generations: 0, every, 2 every, ... and `last`.
std::vector<int> reel_generations(int last, int every);

// The runs of consecutive `generations` (reel_generations) whose champions
// play the same skirmish (`same(a, b)`: the same two chromosomes), as
// (first, last) generation pairs in order: the arms race records one replay
// a run.
std::vector<std::pair<int, int>> distinct_pairings(const std::vector<int>& generations,
                                                   const std::function<bool(int, int)>& same);

std::vector<Stage> coevolution_replay_stages(const CoevolutionContext& c);
// The videos' stages (the replays' stages must have run).
std::vector<Stage> coevolution_video_stages(const CoevolutionContext& c);

}  // namespace micro3d
