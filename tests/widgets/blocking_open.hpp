// A file whose open() blocks, as /proc/kmsg's read does on a quiet system:
// this test program interposes open() and open64() (its own definitions win
// over libc's for every library in the process), and an open of a path
// registered here waits until release_blocking_opens() (or 5 s, once), then
// fails with EACCES.
#pragma once

#include <string>

namespace rotavg::test {

// Opens of exactly `path` (as passed to open) block from now on; each that
// did is counted.
void block_opens_of(const std::string& path);
// Lets blocked opens go on and stops blocking.
void release_blocking_opens();
// How many opens of a registered path were attempted.
int blocked_open_count();

}  // namespace rotavg::test
