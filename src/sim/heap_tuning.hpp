#pragma once

namespace tachopll {

/// Keeps large freed blocks in the process heap for reuse (glibc: mallopt M_MMAP_THRESHOLD 32 MiB,
/// the most it allows, and M_TRIM_THRESHOLD 256 MiB); a no-op on other C libraries. Call once from
/// a program's main, before any thread starts.
///
/// Why: every simulator run allocates its sample records (a phase-kick run's dense record is
/// megabytes) and frees them when scored. Above glibc's default threshold each such block is a
/// fresh mmap, and touching it page-faults once per 4 KiB page: on the fast AMR design that was
/// 15 s of system time out of 87 s of CPU (bench/design_bench.cpp measures the effect). Results
/// do not depend on it.
void KeepLargeBlocksInHeap();

}  // namespace tachopll
