// libFuzzer target for the replay reader: any input must be read or refused
// with a ReplayError, never crash, hang or allocate without bound. Built with
// FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION so that chunk checksums do not
// hide the decoders behind them.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "replays/behaviour.hpp"
#include "replays/replay_error.hpp"
#include "replays/replay_reader.hpp"

namespace {

const std::string& scratch_path() {
  static const std::string path = "/tmp/micro3d_fuzz_" + std::to_string(::getpid()) + ".m3r";
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = scratch_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const micro3d::replay::Replay r = micro3d::replay::load_replay(path);
    // What a reader does next with a replay it accepted must be safe too.
    micro3d::replay::analyse_behaviour(r);
    micro3d::replay::ReplayReader reader(path);
    if (reader.frame_count() > 0) reader.frame(reader.frame_count() - 1);
  } catch (const micro3d::replay::ReplayError&) {
  }
  return 0;
}
