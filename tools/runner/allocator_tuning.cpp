#include "tools/runner/allocator_tuning.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc
#if defined(__GLIBC__)
#include <malloc.h>

#include <cstddef>
#endif

namespace dvlc::tools {

void tune_allocator_for_missions() {
#if defined(__GLIBC__)
  static const bool done = [] {
    mallopt(M_MMAP_THRESHOLD, 64 * 1024 * 1024);   // blocks below 64 MB come from the heap
    mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);  // keep up to 256 MB of free heap top
    mallopt(M_TOP_PAD, 16 * 1024 * 1024);          // grow the heap in 16 MB steps
    // Pre-fault the heap, as real-time control loops do: touch a block of
    // the size a mission's working set reaches and free it again. It stays
    // as free heap top (below the trim limit), so the first decision cycles
    // do not pay the page faults of a growing heap.
    constexpr size_t kPrefault = 48 * 1024 * 1024;  // below the mmap threshold
    // (A volatile write per page: a memset of a block that is freed
    // unread is removed by the compiler.)
    if (void* p = std::malloc(kPrefault)) {
      volatile unsigned char* bytes = static_cast<volatile unsigned char*>(p);
      for (size_t off = 0; off < kPrefault; off += 4096) bytes[off] = 1;
      std::free(p);
    }
    return true;
  }();
  (void)done;
#endif
}

}  // namespace dvlc::tools
