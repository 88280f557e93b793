#include "tools/runner/allocator_tuning.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace dvlc::tools {

void tune_allocator_for_missions() {
#if defined(__GLIBC__)
  static const bool done = [] {
    mallopt(M_MMAP_THRESHOLD, 64 * 1024 * 1024);   // blocks below 64 MB come from the heap
    mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);  // keep up to 256 MB of free heap top
    mallopt(M_TOP_PAD, 16 * 1024 * 1024);          // grow the heap in 16 MB steps
    return true;
  }();
  (void)done;
#endif
}

}  // namespace dvlc::tools
