#include <catch2/catch.hpp>

#include <cstdlib>

#include "sim/heap_tuning.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

// AddressSanitizer replaces malloc (scripts/test-sanitize): glibc's statistics then see none of
// the program's blocks, and its thresholds do not apply.
#if defined(__SANITIZE_ADDRESS__)
#define TACHOPLL_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TACHOPLL_ASAN 1
#endif
#endif

using namespace tachopll;

#if defined(__GLIBC__) && !defined(TACHOPLL_ASAN)
// glibc's default (a 128 KiB threshold that slides up to the largest block freed) maps a fresh
// 24 MiB block with mmap and unmaps it on free; after KeepLargeBlocksInHeap it comes from the
// heap (mallinfo2: `hblkhd` counts mmap'd bytes, `arena` the heap's) and stays there when freed.
TEST_CASE("a large simulator record is carved from the heap and kept there after free", "[sim]") {
  KeepLargeBlocksInHeap();
  constexpr size_t kBytes = 24u << 20;
  const struct mallinfo2 before = mallinfo2();
  void* block = std::malloc(kBytes);
  REQUIRE(block != nullptr);
  static_cast<volatile char*>(block)[kBytes - 1] = 1;  // the block is used
  const struct mallinfo2 during = mallinfo2();
  CHECK(during.hblkhd < before.hblkhd + kBytes);  // not mmap'd
  CHECK(during.arena >= before.arena + kBytes / 2);
  std::free(block);
  const struct mallinfo2 after = mallinfo2();
  CHECK(after.arena + kBytes / 8 >= during.arena);  // not trimmed back to the kernel
}
#else
TEST_CASE("a large simulator record is carved from the heap and kept there after free", "[sim]") {
  KeepLargeBlocksInHeap();  // a no-op off glibc; under ASan its allocator is not glibc's
  SUCCEED("not glibc's allocator");
}
#endif
