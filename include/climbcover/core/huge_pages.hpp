// Transparent huge pages for memory about to be touched for the first
// time. On the project's virtual machines a first-touch page fault costs
// microseconds per 4 KiB page; a 2 MiB huge page takes one fault for 512 of
// them. Used by the planner's large per-cell arrays (plan/large_buffer.hpp)
// and by the command line's heap set-up (cli/first_touch.cpp).
#pragma once
#include <cstddef>

namespace climbcover::detail {

// Asks for huge pages on the whole 2 MiB-aligned pages inside [p, p + bytes).
// Advice only: nothing happens where THP is off or the range holds no whole
// huge page.
void adviseHugePages(void* p, std::size_t bytes);

}  // namespace climbcover::detail
