#include "validate/process_heap.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace sk {

// glibc's malloc grows its heap with brk: with a large top pad, its first growth makes room
// for all such a process needs; that range is marked for huge pages and kept (trim
// threshold), for the allocations to come.
void heap_in_huge_pages() {
  constexpr std::size_t kHeap = 256u << 20, kHuge = 2u << 20;
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  mallopt(M_TOP_PAD, static_cast<int>(kHeap));
  auto* before = static_cast<char*>(sbrk(0));
  char* after = before;
  std::vector<void*> blocks;  // until the heap grows (what is left at its top goes first)
  while (blocks.size() < 256 && after == before) {
    blocks.push_back(std::malloc(16 << 10));
    after = static_cast<char*>(sbrk(0));
  }
  if (after - before >= static_cast<std::ptrdiff_t>(kHeap)) {
    auto first = (reinterpret_cast<std::uintptr_t>(before) + kHuge - 1) & ~(kHuge - 1);
    auto last = reinterpret_cast<std::uintptr_t>(after) & ~(kHuge - 1);
    madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
  for (void* p : blocks) std::free(p);
  mallopt(M_TOP_PAD, 16 << 20);  // later growths: 16 MiB at a time, in plain pages
}

}  // namespace sk
