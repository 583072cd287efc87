// Keeping freed memory in the process for the next build. glibc returns a large free block to
// the kernel (an allocation above its mmap threshold, or a free heap top above its trim
// threshold), so the next build's arrays are fresh pages again, and on a virtual machine every
// first touch of a 4 KiB page is a costly fault. Its thresholds adapt to the sizes freed, but
// a build allocates and frees arrays of many sizes, and measured in one process, build after
// build: the sbvh build of balls-s4 took 7.4 ms against 3.3 ms with memory kept, binned SAH on
// gears-s4 25 ms against 7.7 (most of it page faults). So the harness keeps what it frees:
// blocks below 32 MiB come from the heap and a free heap top is kept up to 1 GiB. Arrays above
// 32 MiB are still mapped afresh (and advised for huge pages, core/huge_pages.hpp). It changes
// only where memory comes from, never a result. Embree's builds gain from it too, and more
// than ours where a large build came before (results/build_time: its terrain 10^6 build
// 305 -> 155 ms after one), since its allocations are below the threshold and ours are not.
#pragma once

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace cb {

inline void retain_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // fixed: also stops glibc adapting it
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace cb
