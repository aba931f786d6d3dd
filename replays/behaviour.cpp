#include "replays/behaviour.hpp"

namespace micro3d::replay {

Behaviour analyse_behaviour(const Replay&) {
  return {};  // placeholder until the metrics land (issue 4, in progress)
}

}  // namespace micro3d::replay
