#pragma once
// The C library's allocator, set up for a knotbench process: frame buffers in huge pages.
//
// llvmpipe keeps an animation's multisampled colour and depth buffers, its resolve target
// and its shadow maps in blocks of 4 to 32 MB from malloc, and glibc gives each such block
// its own mapping of 4 KB pages by default, each page faulted in when it is first touched.
// So, once at start-up, before any thread but the first allocates:
// - every thread allocates from the one heap (M_ARENA_MAX 1; an animation's second
//   rendering thread and its encoder included);
// - blocks up to 32 MB come from that heap, not from a mapping of their own
//   (M_MMAP_THRESHOLD), and freed memory stays in it (M_TRIM_THRESHOLD), so a block freed
//   is reused without new page faults;
// - the heap is grown once by `reserve` bytes of address space, and that range is advised
//   for transparent huge pages (madvise MADV_HUGEPAGE), which the kernel uses where its
//   setting is `madvise` or `always`.
// Only the address space is reserved: pages are still taken as they are first touched.
// Under a limit on the address space or the data segment (ulimit -v, -d) the reserve is at
// most a quarter of the limit, and below 64 MB there is none (no huge pages then).
// The frames are the same bytes either way. What it saves is page faults: as whole
// processes, a single 1280x720 picture takes about a quarter less time, a 1280x720 orbit
// and the README's tying videos 4-6 % less; the rate of frames timed inside a long process
// does not move (docs/performance.md, "Frame buffers in huge pages").
//
// KNOT_LARGE_PAGES=0 in the environment leaves the allocator as the C library set it up (1,
// or the variable unset or empty, is the default; another value is an input error, which
// the CLI reports before anything else, exit 2). Where the C library is not glibc, or under
// a sanitizer's allocator, nothing is changed. What cannot be set up is left as it was.

#include <cstddef>
#include <string>

namespace knot::app {

struct ProcessMemory {
  bool configured = false;      // the allocator's settings above were made
  std::size_t advised = 0;      // bytes of the heap advised for huge pages (0: none)
  std::string error;            // KNOT_LARGE_PAGES is neither 0 nor 1 (nothing was changed)
};

constexpr std::size_t kLargePageReserve = std::size_t(1) << 30;  // address space, not memory

// Whether this build can set the allocator up at all: glibc on Linux, no sanitizer's
// allocator in its place. Elsewhere configureProcessMemory only checks KNOT_LARGE_PAGES.
#if defined(__has_feature)
#define KNOT_HAS_FEATURE(x) __has_feature(x)
#else
#define KNOT_HAS_FEATURE(x) 0
#endif
#if defined(__GLIBC__) && defined(__linux__) && !defined(__SANITIZE_ADDRESS__) && \
    !KNOT_HAS_FEATURE(address_sanitizer) && !KNOT_HAS_FEATURE(memory_sanitizer) && !KNOT_HAS_FEATURE(thread_sanitizer)
#define KNOT_PROCESS_MEMORY_TUNABLE 1
inline constexpr bool kProcessMemoryTunable = true;
#else
inline constexpr bool kProcessMemoryTunable = false;
#endif
#undef KNOT_HAS_FEATURE

// Sets the allocator up as above, once per process (later calls return the first result).
// The CLI calls it first thing; library users and the tests' processes keep glibc's defaults.
ProcessMemory configureProcessMemory(std::size_t reserve = kLargePageReserve);

}  // namespace knot::app
