#pragma once
// Proving that a code path does not touch the heap (what a 1 kHz control loop needs from compute()).
//
// NoAllocationGuard counts every heap allocation the process makes while it is active:
//  - every form of the global operator new (a counting replacement, tests/support/no_allocation.cpp);
//  - the C allocation functions (malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign),
//    which is where Eigen allocates (its aligned_malloc calls std::malloc, not operator new): on glibc
//    by interposing them (they forward to glibc's __libc_* functions), and under AddressSanitizer or
//    ThreadSanitizer through the sanitizer's malloc hook.
// Neither needs assertions, so the guard works the same in every build type (NDEBUG included), and no
// special macro is needed: the library and the tests are compiled as users compile them.
// kCountsMalloc says whether the platform allows the second part; where it does not, only operator new
// is counted and the suites that need more skip with a message.
//
// Usage (keep gtest assertions outside the guarded region: a failing assertion allocates):
//
//     vereshchagin::test::NoAllocationGuard guard;
//     solver.compute(...);
//     const std::size_t allocations = guard.stop();
//     EXPECT_EQ(allocations, 0u);
//
// The counter is global (all threads); run guarded code single-threaded.

#include <cstddef>

namespace vereshchagin::test {

/// Number of heap allocations since the program started (see the file comment for what is counted).
/// Defined in tests/support/no_allocation.cpp.
std::size_t allocationCount() noexcept;

/// True when the C allocation functions (and so Eigen's allocations) are counted too.
bool countsMalloc() noexcept;

/// RAII: from construction until stop() (or destruction), counts heap allocations. Guards nest.
class NoAllocationGuard {
 public:
  NoAllocationGuard() noexcept : start_(allocationCount()) {}
  ~NoAllocationGuard() { stop(); }
  NoAllocationGuard(const NoAllocationGuard&) = delete;
  NoAllocationGuard& operator=(const NoAllocationGuard&) = delete;

  /// Allocations since construction (frozen once stopped).
  std::size_t allocations() const noexcept { return active_ ? allocationCount() - start_ : count_; }

  /// Ends the guarded region (idempotent) and returns the number of allocations inside it.
  std::size_t stop() noexcept {
    if (active_) {
      count_ = allocationCount() - start_;
      active_ = false;
    }
    return count_;
  }

 private:
  std::size_t start_;
  std::size_t count_ = 0;
  bool active_ = true;
};

/// Runs f() under a NoAllocationGuard and returns the number of allocations it made.
template <typename F>
std::size_t countAllocations(F&& f) {
  NoAllocationGuard guard;
  f();
  return guard.stop();
}

}  // namespace vereshchagin::test
