#include "sim/heap_tuning.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc, which the #if below reads

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace tachopll {

void KeepLargeBlocksInHeap() {
#if defined(__GLIBC__)
  // Setting either threshold also turns off glibc's own sliding threshold, so both are set, and
  // the mmap threshold first: 32 MiB is glibc's limit on 64-bit, 16 MiB on 32-bit (mallopt
  // returns 0 above it). If neither takes, glibc's defaults stay.
  if (mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 0 && mallopt(M_MMAP_THRESHOLD, 16 * 1024 * 1024) == 0) return;
  mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
#endif
}

}  // namespace tachopll
