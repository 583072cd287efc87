// Keeping freed memory in the process for the next build. glibc returns a large free block to
// the kernel (an allocation above its mmap threshold, or a free heap top above its trim
// threshold), so the next build's arrays are fresh pages again, and on a virtual machine every
// first touch of a 4 KiB page is a costly fault. Its thresholds adapt to the sizes freed, but
// a build allocates and frees arrays of many sizes, and measured in one process, build after
// build: the sbvh build of balls-s4 took 7.4 ms against 3.3 ms with memory kept, binned SAH on
// gears-s4 25 ms against 7.7 (most of it page faults). So the harness keeps what it frees: the
// main thread's blocks all come from the heap (no block is mapped by itself, whatever its size)
// and a free heap top is kept up to 1 GiB. With only blocks below 32 MiB kept (glibc's largest
// mmap threshold) the terrain's 10^6-triangle arrays were mapped afresh every build, and its
// sbvh build read 777-949 ms by what the cells before it had freed; with all kept (and sbvh's
// node vectors advised for huge pages) 478 ms, the median of three runs (results/build_time,
// session 16). Blocks a worker thread allocates beyond its arena's 64 MiB heaps may still be
// mapped by glibc. It changes only where memory comes from, never a result, and applies to
// Embree as to ours (its terrain medium build read 146-306 ms by the same accident before);
// the price is a larger peak (the build-time sweep: 0.9 -> 1.4 GB).
#pragma once

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace cb {

inline void retain_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // fixed: also stops glibc adapting it
  mallopt(M_MMAP_MAX, 0);               // and above it, from the heap too
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace cb
