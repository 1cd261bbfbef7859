#pragma once
/// \file
/// Memory hints for large, freshly allocated arrays.

#include <cstddef>

namespace brace {

/// Asks the kernel to back the 2 MiB-aligned part of [p, p + bytes) with transparent huge pages
/// (Linux madvise(MADV_HUGEPAGE); a no-op elsewhere, or when the system refuses). Call before the
/// first write: touching a fresh 4 KiB page costs a page fault, and the influence matrices of
/// 4,000 panels at 10 k (2.56 GB) took 5.9 s of faults on this machine's VM, 3.6 s with the hint
/// (bench/RESULTS.md Sec. 6).
void advise_huge_pages(void* p, std::size_t bytes) noexcept;

}  // namespace brace
