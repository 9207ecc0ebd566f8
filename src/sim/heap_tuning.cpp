#include "sim/heap_tuning.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc, which the test below needs

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace tachopll {

void KeepLargeBlocksInHeap() {
#if defined(__GLIBC__)
  // Setting either threshold also turns off glibc's own sliding threshold, so both are set.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
#endif
}

}  // namespace tachopll
