#include "first_touch.hpp"

#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>
#endif

#include "climbcover/core/huge_pages.hpp"

namespace climbcover::cli {

// Measured on the 2-core VM that CI and the team use (`perf stat -r 10
// climbcover plan -q demo/assets -o P`, docs/performance.md, "Command
// line"): 8 120 page faults and 207 ms of CPU with glibc's defaults, 1 755
// and 118 ms with this (glibc's own tunables hugetlb=1 and top_pad=64 MB,
// which need an environment variable, gave 1 092 and 136 ms in another
// minute). A fault costs the VM several microseconds, and a
// short command touches each page of its buffers once: the faults were
// most of its system time and the difference between a fresh process and
// the warm benchmark loop. The planner's per-cell arrays of large grids
// are advised the same way where they are allocated
// (plan/large_buffer.hpp); this covers everything else a command
// allocates. Where THP is off ("never"), madvise changes nothing; the
// sanitizers bring their own allocator, so nothing is done there.
void preferLargePages() {
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
  constexpr std::size_t kPad = std::size_t(64) << 20;
  mallopt(M_ARENA_MAX, 1);                   // worker threads allocate from the same (advised) heap
  mallopt(M_MMAP_THRESHOLD, 32 << 20);       // buffers up to 32 MB come from the heap and are reused
  mallopt(M_TRIM_THRESHOLD, 256 << 20);      // freed memory stays for the next buffer
  mallopt(M_TOP_PAD, int(kPad));             // the heap grows 64 MB at a time
  // Grow the heap once now (a block larger than its free top), and advise
  // the whole grown range.
  char* probe = static_cast<char*>(std::malloc(kPad / 4));
  if (!probe) return;
  char* top = static_cast<char*>(sbrk(0));
  // Advised while the block is held (the range then stays the heap's:
  // M_TRIM_THRESHOLD), then given back for the command's buffers.
  if (top > probe) detail::adviseHugePages(probe, std::size_t(top - probe));
  std::free(probe);
#endif
}

}  // namespace climbcover::cli
