#pragma once
// The C library's heap, set up for rendering frame after frame. llvmpipe
// frees and reallocates its scene memory every frame, and every frame's
// buffers are megabytes: by default glibc gives the top of the heap back to
// the kernel whenever enough of it is free (and maps blocks above a moving
// size threshold on their own), so each frame moved the heap's end down and
// up again and had every page faulted in and zeroed anew. Keeping freed
// memory for reuse took about 8% off a video's wall time and half its
// system time (docs/PERFORMANCE.md, "The heap"). Call once, first thing.
namespace micro3d::render {

void tune_heap_for_frames();

}  // namespace micro3d::render
