// A field cut short by the end of the file never reaches an allocation. This executable
// replaces the global operator new to count what is allocated while a file is read, so it is
// kept apart from test_io.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "spinpdr/core/errors.h"
#include "spinpdr/io/rawlog_reader.h"
#include "test_support.h"

namespace {

std::atomic<bool> g_counting{false};
std::atomic<std::size_t> g_allocated{0};
// Past this much a counted scope gets bad_alloc, so that a regression fails the test instead
// of growing a deque of billions of entries on the test machine.
constexpr std::size_t kCap = std::size_t{256} << 20;

}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed) && g_allocated.fetch_add(n) + n > kCap)
    throw std::bad_alloc();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// Not inlined: GCC would otherwise see free() on what it takes for the built-in operator new's
// memory and warn of a mismatch (-Wmismatched-new-delete), although both are replaced here.
[[gnu::noinline]] void operator delete(void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace spinpdr::io {
namespace {

// fuzz_rawlog's input (out of memory): a CActionCollection header and 3 of its count's 4
// bytes, then the end of the file. MRPT read the 3 bytes, kept the fourth from the stack and
// resized its deque of actions to that count.
TEST(PartialReads, ACountCutByTheEndOfTheFileAllocatesNothingBig) {
  test::TempDir dir;
  const std::string path = dir.file("cut.rawlog");
  test::write_bytes(path, std::string("\x9cmrpt::obs::CActionCollection\x00rpd", 33));
  std::string message;
  g_allocated = 0;
  g_counting = true;
  try {
    RawlogReader r(path);
  } catch (const core::IoError& e) {
    message = e.what();
  }
  g_counting = false;
  // Reading a 33-byte file and forming a message: kilobytes. The count's 3 bytes alone are
  // 6.6 million actions (over 100 MB of deque).
  EXPECT_LT(g_allocated.load(), std::size_t{1} << 20);
  EXPECT_NE(message.find(path + ": not an MRPT rawlog"), std::string::npos) << message;
  EXPECT_EQ(message.find("memory"), std::string::npos) << message;
}

}  // namespace
}  // namespace spinpdr::io
