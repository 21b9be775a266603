#include "app/exec/process_memory.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>

#include <sys/resource.h>
#include <unistd.h>

#include "support/scoped_env.hpp"

namespace knot::app {
namespace {

// Each case changes the allocator of the whole process, so it runs in a child process
// (a death test with the threadsafe style: the test binary started again for this case).

constexpr std::size_t kFrameBuffer = std::size_t(1280) * 720 * 4 * 4;  // 720p, 4x MSAA, RGBA8

bool hugePagesPossible() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string s;
  std::getline(f, s);
  return !s.empty() && s.find("[never]") == std::string::npos;
}

// True if the mapping holding p is advised for huge pages ("hg" in its VmFlags).
bool advisedForHugePages(const void* p) {
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    unsigned long long lo = 0, hi = 0;
    char dash = 0;
    if (std::sscanf(line.c_str(), "%llx%c%llx", &lo, &dash, &hi) == 3 && dash == '-') {
      inside = lo <= a && a < hi;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return (line + " ").find(" hg ") != std::string::npos;
  }
  return false;
}

// A frame buffer's block, touched as a renderer would, then checked.
bool frameBufferAdvised() {
  auto* block = static_cast<unsigned char*>(std::malloc(kFrameBuffer));
  if (!block) return false;
  std::memset(block, 1, kFrameBuffer);
  const bool advised = advisedForHugePages(block + kFrameBuffer / 2);
  std::free(block);
  return advised;
}

class ProcessMemoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!kProcessMemoryTunable) GTEST_SKIP() << "not glibc's allocator here (another C library, or a sanitizer's)";
    if (!hugePagesPossible()) GTEST_SKIP() << "this kernel has transparent huge pages off";
    GTEST_FLAG_SET(death_test_style, "threadsafe");
  }
};

TEST_F(ProcessMemoryTest, WithoutItAFrameBufferIsNotInHugePages) {
  // The advice check of the next case can fail: glibc's default maps such a block on its
  // own, with no advice.
  EXPECT_EXIT(std::exit(frameBufferAdvised() ? 1 : 0), ::testing::ExitedWithCode(0), "");
}

TEST_F(ProcessMemoryTest, AFrameBufferOfAnyThreadIsInTheAdvisedHeapWhichKeepsItsReserve) {
  EXPECT_EXIT(
      {
        const ProcessMemory m = configureProcessMemory();
        if (!m.configured || m.advised < kLargePageReserve / 2) std::exit(2);
        const void* end = sbrk(0);
        if (!frameBufferAdvised()) std::exit(3);
        bool other = false;  // a second rendering thread's buffers too (one heap for all)
        std::thread([&] { other = frameBufferAdvised(); }).join();
        if (!other) std::exit(4);
        // The blocks freed above stayed in the heap for the next ones: the heap kept its
        // reserve (glibc's default trim threshold gives the top back to the kernel at the
        // first free).
        if (sbrk(0) != end) std::exit(5);
        // Once per process: a second call changes nothing and says what the first did.
        if (configureProcessMemory().advised != m.advised) std::exit(6);
        std::exit(0);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST_F(ProcessMemoryTest, UnderALimitOnTheDataSegmentTheReserveIsAQuarterOfIt) {
  EXPECT_EXIT(
      {
        rlimit lim{};
        getrlimit(RLIMIT_DATA, &lim);
        lim.rlim_cur = rlim_t(1) << 30;  // ulimit -d 1048576
        if (setrlimit(RLIMIT_DATA, &lim) != 0) std::exit(2);
        const ProcessMemory m = configureProcessMemory();
        const std::size_t quarter = std::size_t(1) << 28;
        // The reserve and the 1 MB block that grew the heap by it, in whole pages.
        const std::size_t slack = std::size_t(4) << 20;
        std::exit(m.configured && m.advised + slack >= quarter && m.advised <= quarter + slack ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST_F(ProcessMemoryTest, ABadKnotLargePagesIsAnErrorAndLeavesTheAllocatorAlone) {
  EXPECT_EXIT(
      {
        test::ScopedEnv bad("KNOT_LARGE_PAGES", "off");
        const ProcessMemory m = configureProcessMemory();
        std::exit(m.error == "KNOT_LARGE_PAGES: 'off' is not 0 or 1 (0 keeps the C library's allocator settings)" &&
                          !m.configured && !frameBufferAdvised()
                      ? 0
                      : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST_F(ProcessMemoryTest, KnotLargePagesZeroLeavesTheAllocatorAlone) {
  EXPECT_EXIT(
      {
        test::ScopedEnv off("KNOT_LARGE_PAGES", "0");
        const ProcessMemory m = configureProcessMemory();
        std::exit(!m.configured && m.advised == 0 && m.error.empty() && !frameBufferAdvised() ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace knot::app
