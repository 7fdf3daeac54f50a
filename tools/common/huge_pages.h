// Large buffers (the function-test runner's 10^6-case inputs, outputs and references: tens of
// MB each) are touched for the first time page by page, and on these virtual machines each
// 4 KiB page fault costs more than the work done on the page. Asking for transparent huge pages
// before the first touch (Debian's THP mode is "madvise") cuts the faults 512x. Measured with
// `shadekit bench runner` (1M-case test): 0.94 M checked evaluations/s without, see docs/bench.
#pragma once
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sk {

// Advises huge pages for the 2 MiB-aligned part of [p, p + bytes); a no-op for small buffers
// or where the kernel refuses (the memory works the same, only slower to fault in).
inline void advise_huge_pages(void* p, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  auto lo = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  auto hi = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
  if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
}

// v.reserve(n), with huge pages advised for new storage before anything touches it.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  if (v.capacity() >= n) return;
  std::vector<T> fresh;
  fresh.reserve(n);
  advise_huge_pages(fresh.data(), n * sizeof(T));
  fresh.insert(fresh.end(), v.begin(), v.end());
  v.swap(fresh);
}

// v.assign(n, value) through reserve_huge.
template <class T>
void assign_huge(std::vector<T>& v, std::size_t n, const T& value) {
  v.clear();
  reserve_huge(v, n);
  v.assign(n, value);
}

}  // namespace sk
