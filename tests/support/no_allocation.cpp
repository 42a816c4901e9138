// The allocation counting behind no_allocation.hpp: a counting replacement of the global operator new
// (every C++17 form), and the C allocation functions counted by interposition (glibc) or by the
// sanitizer's malloc hook. Linked into every test program through vereshchagin_test_support.

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

#include "support/no_allocation.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define VERESHCHAGIN_TEST_SANITIZER_MALLOC 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define VERESHCHAGIN_TEST_SANITIZER_MALLOC 1
#endif

#if defined(VERESHCHAGIN_TEST_SANITIZER_MALLOC)
#if __has_include(<sanitizer/allocator_interface.h>)
#include <sanitizer/allocator_interface.h>
#else
// Debian's gcc ships the sanitizer runtimes but not their headers: the hook as the runtime declares it.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
#endif
#elif defined(__GLIBC__)
#define VERESHCHAGIN_TEST_INTERPOSE_MALLOC 1
#endif

namespace {

std::atomic<std::size_t> g_allocations{0};

void count() noexcept { g_allocations.fetch_add(1, std::memory_order_relaxed); }

#if defined(VERESHCHAGIN_TEST_SANITIZER_MALLOC)
// Every allocation of the sanitizer's allocator (operator new goes through std::malloc below).
void countingMallocHook(const volatile void*, std::size_t) { count(); }
void ignoringFreeHook(const volatile void*) {}
// Both hooks must be given: with a null one the runtime installs neither and returns 0.
const int g_hook_installed = __sanitizer_install_malloc_and_free_hooks(countingMallocHook, ignoringFreeHook);
constexpr bool kMallocCounted = true;
#elif defined(VERESHCHAGIN_TEST_INTERPOSE_MALLOC)
constexpr bool kMallocCounted = true;
#else
constexpr bool kMallocCounted = false;
#endif

void* allocate(std::size_t size) noexcept {
  if (!kMallocCounted) count();  // else std::malloc counts it
  return std::malloc(size == 0 ? 1 : size);
}

void* allocateAligned(std::size_t size, std::align_val_t alignment) noexcept {
  if (!kMallocCounted) count();
  const std::size_t a = static_cast<std::size_t>(alignment);
  const std::size_t rounded = ((size == 0 ? 1 : size) + a - 1) / a * a;  // aligned_alloc needs a multiple
  return std::aligned_alloc(a, rounded);
}

void* orThrow(void* p) {
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

}  // namespace

std::size_t vereshchagin::test::allocationCount() noexcept { return g_allocations.load(std::memory_order_relaxed); }

bool vereshchagin::test::countsMalloc() noexcept {
#if defined(VERESHCHAGIN_TEST_SANITIZER_MALLOC)
  return g_hook_installed != 0;
#else
  return kMallocCounted;
#endif
}

#if defined(VERESHCHAGIN_TEST_INTERPOSE_MALLOC)
// glibc's own entry points; the definitions below take precedence over libc's for the whole program
// (ELF symbol interposition) and forward to them. free stays glibc's.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) noexcept {
  count();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  count();
  return __libc_calloc(n, size);
}
void* realloc(void* pointer, std::size_t size) noexcept {
  count();
  return __libc_realloc(pointer, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}
#endif

void* operator new(std::size_t size) { return orThrow(allocate(size)); }
void* operator new[](std::size_t size) { return orThrow(allocate(size)); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return allocate(size); }
void* operator new(std::size_t size, std::align_val_t a) { return orThrow(allocateAligned(size, a)); }
void* operator new[](std::size_t size, std::align_val_t a) { return orThrow(allocateAligned(size, a)); }
void* operator new(std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocateAligned(size, a);
}
void* operator new[](std::size_t size, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocateAligned(size, a);
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
