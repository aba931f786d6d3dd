#include "render/heap_tuning.hpp"

#include <malloc.h>

namespace micro3d::render {

void tune_heap_for_frames() {
  // Free memory stays in the heap until 512 MiB of it is free at the top, and
  // blocks below 32 MiB (frames up to 4K in RGBA) come from the heap rather
  // than from maps of their own. Fixed values also stop glibc's threshold
  // from moving with each freed block.
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
}

}  // namespace micro3d::render
