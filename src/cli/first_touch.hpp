// First-touch costs of a short command: how the process's heap is set up
// before anything is allocated (first_touch.cpp says what it measured).
#pragma once

namespace climbcover::cli {

// Call first in main: a heap that grows in large steps, advised for
// transparent huge pages, so that a command's buffers take a few faults
// of 2 MB instead of thousands of 4 kB.
void preferLargePages();

}  // namespace climbcover::cli
