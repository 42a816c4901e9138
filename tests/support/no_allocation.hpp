#pragma once
// Proving that a code path does not touch the heap (what a 1 kHz control loop needs from compute()).
//
// Two mechanisms are needed, because Eigen does not allocate through operator new: its
// aligned_malloc calls std::malloc directly.
//
//  1. Eigen's own hook. When EIGEN_RUNTIME_NO_MALLOC is defined, every Eigen heap allocation first
//     checks a run-time flag; NoAllocationGuard clears that flag, so an Eigen allocation inside the
//     guard fails an eigen_assert (the process aborts with "heap allocation is forbidden"). This
//     needs assertions enabled (no NDEBUG; the `test` preset builds with -O2 and without NDEBUG).
//     Define the macro for EVERY translation unit of the executable, e.g.
//         target_compile_definitions(my_tests PRIVATE EIGEN_RUNTIME_NO_MALLOC)
//     Mixing translation units with and without it in one program gives two different definitions of
//     Eigen's inline allocation functions (an ODR violation). Without the macro the guard still counts
//     operator new but cannot see Eigen; kChecksEigenAllocations tells which, so a suite can assert it.
//
//  2. A counting replacement of the global operator new / operator delete (every C++17 form,
//     including nothrow and over-aligned), for allocations that do not come from Eigen (std::vector,
//     std::function, std::string, ...). A replacement may be defined only once per program, so it
//     lives in tests/support/no_allocation.cpp: add that file to the SOURCES of each executable that
//     includes this header (and to no other). Forgetting it is a link error
//     (undefined vereshchagin::test::allocationCount), never a silently passing test.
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

#include <Eigen/Core>

namespace vereshchagin::test {

/// Number of calls to any global operator new (all forms) since the program started.
/// Defined in tests/support/no_allocation.cpp.
std::size_t allocationCount() noexcept;

#ifdef EIGEN_RUNTIME_NO_MALLOC
inline constexpr bool kChecksEigenAllocations = true;
#else
inline constexpr bool kChecksEigenAllocations = false;
#endif

/// RAII: from construction until stop() (or destruction), counts operator-new calls and forbids
/// Eigen heap allocations (when EIGEN_RUNTIME_NO_MALLOC is defined). Guards nest: each restores the
/// Eigen setting it found.
class NoAllocationGuard {
 public:
  NoAllocationGuard() noexcept : start_(allocationCount()) {
#ifdef EIGEN_RUNTIME_NO_MALLOC
    eigen_was_allowed_ = Eigen::internal::is_malloc_allowed();
    Eigen::internal::set_is_malloc_allowed(false);
#endif
  }
  ~NoAllocationGuard() { stop(); }
  NoAllocationGuard(const NoAllocationGuard&) = delete;
  NoAllocationGuard& operator=(const NoAllocationGuard&) = delete;

  /// operator-new calls since construction (frozen once stopped).
  std::size_t allocations() const noexcept { return active_ ? allocationCount() - start_ : count_; }

  /// Ends the guarded region (idempotent) and returns the number of operator-new calls inside it.
  std::size_t stop() noexcept {
    if (active_) {
      count_ = allocationCount() - start_;
      active_ = false;
#ifdef EIGEN_RUNTIME_NO_MALLOC
      Eigen::internal::set_is_malloc_allowed(eigen_was_allowed_);
#endif
    }
    return count_;
  }

 private:
  std::size_t start_;
  std::size_t count_ = 0;
  bool active_ = true;
#ifdef EIGEN_RUNTIME_NO_MALLOC
  bool eigen_was_allowed_ = true;
#endif
};

/// Runs f() under a NoAllocationGuard and returns the number of operator-new calls it made.
template <typename F>
std::size_t countAllocations(F&& f) {
  NoAllocationGuard guard;
  f();
  return guard.stop();
}

}  // namespace vereshchagin::test
