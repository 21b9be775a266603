#include "app/exec/process_memory.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>

#if defined(KNOT_PROCESS_MEMORY_TUNABLE)
#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace knot::app {

namespace {

// The input error of KNOT_LARGE_PAGES's value ("" where it is unset, empty, 0 or 1).
std::string valueError(const char* v) {
  if (!v || !*v || std::strcmp(v, "0") == 0 || std::strcmp(v, "1") == 0) return {};
  return std::string("KNOT_LARGE_PAGES: '") + v + "' is not 0 or 1 (0 keeps the C library's allocator settings)";
}

#if defined(KNOT_PROCESS_MEMORY_TUNABLE)
// The settings of the header's comment; `result.configured` and `advised` say what was made.
void tuneAllocator(std::size_t reserve, ProcessMemory& result) {
  constexpr int kMmapThreshold = 32 << 20;  // glibc's largest (half a non-main heap)
  constexpr int kDefaultTopPad = 128 << 10;
  if (mallopt(M_ARENA_MAX, 1) != 1 || mallopt(M_MMAP_THRESHOLD, kMmapThreshold) != 1 ||
      mallopt(M_TRIM_THRESHOLD, 0x7fffffff) != 1)
    return;
  result.configured = true;
  // Under a limit on the address space or the data segment (ulimit -v, -d), reserve at
  // most a quarter of it, so that the reserve does not take the room other mappings need.
  for (int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    rlimit lim{};
    if (getrlimit(resource, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY && lim.rlim_cur / 4 < reserve)
      reserve = static_cast<std::size_t>(lim.rlim_cur / 4);
  }
  if (reserve < (std::size_t(64) << 20) || reserve > (std::size_t(1) << 40)) return;
  // Grow the heap now, by the reserve: the next block that does not fit in the heap's top
  // makes glibc extend it by the block plus the top pad. The pointer is volatile so that
  // the compiler cannot drop the pair of calls.
  mallopt(M_TOP_PAD, static_cast<int>(reserve < 0x7fffffff ? reserve : 0x7fffffff));
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  void* volatile block = std::malloc(1 << 20);
  std::free(block);
  const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  mallopt(M_TOP_PAD, kDefaultTopPad);  // later growth (past the reserve) as glibc's default
  // No growth of the break (glibc fell back to mappings, or the address space was
  // refused): nothing to advise.
  if (before == std::uintptr_t(-1) || after == std::uintptr_t(-1) || after <= before) return;
  // madvise takes whole pages; the kernel puts huge pages where they fit in the range.
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const std::uintptr_t first = (before + page - 1) & ~(page - 1);
  const std::uintptr_t last = after & ~(page - 1);
  if (last > first && madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE) == 0)
    result.advised = last - first;
}
#else
void tuneAllocator(std::size_t, ProcessMemory&) {}
#endif

ProcessMemory configure(std::size_t reserve) {
  ProcessMemory result;
  const char* v = std::getenv("KNOT_LARGE_PAGES");
  result.error = valueError(v);
  if (result.error.empty() && !(v && std::strcmp(v, "0") == 0)) tuneAllocator(reserve, result);
  return result;
}

}  // namespace

ProcessMemory configureProcessMemory(std::size_t reserve) {
  static std::once_flag once;
  static ProcessMemory result;
  std::call_once(once, [&] { result = configure(reserve); });
  return result;
}

}  // namespace knot::app
