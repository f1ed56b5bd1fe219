// Large vectors backed by 2 MB pages where Linux allows it.
//
// resize_with_huge_pages(v, n) sizes v to n elements (value-initialized, as
// resize does) after asking Linux (madvise MADV_HUGEPAGE) to back the 2 MB-
// aligned interior of a fresh buffer of at least 4 MB with huge pages.
// Why: on this project's VMs a page fault costs microseconds, and first
// touching a fresh buffer 4 kB at a time cost `femesh quality` of 10^6 hexes
// more than some of its passes; with transparent huge pages in "madvise" mode
// (Debian's default) one fault serves 512 pages. The advice changes nothing
// else, and nothing where it is not supported. Only for a v that is empty or
// smaller than n (a buffer about to be allocated).
#pragma once

#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace femesh {

template <class T, class Allocator>
void resize_with_huge_pages(std::vector<T, Allocator>& v, size_t n) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  if (n * sizeof(T) >= 2 * kHugePage && v.capacity() < n) {
    v.reserve(n);  // allocated, not yet touched
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t end = begin + n * sizeof(T);
    const std::uintptr_t lo = (begin + kHugePage - 1) / kHugePage * kHugePage;
    const std::uintptr_t hi = end / kHugePage * kHugePage;
    if (hi > lo) ::madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
  }
#endif
  v.resize(n);
}

}  // namespace femesh
