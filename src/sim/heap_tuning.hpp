#pragma once

namespace tachopll {

/// Keeps large freed blocks in the process heap for reuse (glibc: mallopt M_MMAP_THRESHOLD 32 MiB,
/// the most it allows on 64-bit (16 MiB on 32-bit), and M_TRIM_THRESHOLD 256 MiB); a no-op on
/// other C libraries and under AddressSanitizer (its own allocator). Call once from a program's
/// main, before any thread starts (the CLI, the benches and the tests do).
///
/// Why: every simulator run allocates its sample records (a phase-kick run's dense record is
/// megabytes) and frees them when scored. Above glibc's default threshold each such block is a
/// fresh mmap, and touching it page-faults once per 4 KiB page: `tachopll design` on the fast
/// AMR spent 15.2 s in the kernel (and 71.3 s in user code) and took 50.7 s wall; with this call,
/// 0.2 s and 29.9 s (/usr/bin/time, stop 23). Results do not depend on it.
void KeepLargeBlocksInHeap();

}  // namespace tachopll
