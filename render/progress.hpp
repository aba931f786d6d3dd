#pragma once
// A progress bar on a terminal (frames, frames per second, time left);
// nothing when stderr is not a terminal or when quiet.
#include <chrono>
#include <string>

namespace micro3d::render {

class Progress {
 public:
  Progress(std::string what, int total, bool enabled);
  void update(int done);
  void finish();

 private:
  std::string what_;
  int total_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace micro3d::render
