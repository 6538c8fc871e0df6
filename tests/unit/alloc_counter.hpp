// Counts every global operator new and every malloc, so a test can assert that a block of
// code does not allocate (catches Eigen temporaries, std containers and allocations in
// compiled libraries). Include in one translation unit per test executable.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace rnsim_test {
inline std::atomic<long>& allocationCount() {
  static std::atomic<long> n{0};
  return n;
}
}  // namespace rnsim_test

// Library code compiled outside the test (the simulator, CVODE) allocates through malloc,
// which Eigen uses directly too, so malloc is counted as well: under AddressSanitizer
// (which owns malloc) through its allocation hook, otherwise by interposing glibc's
// malloc family in the executable.
#if defined(__SANITIZE_ADDRESS__)
#define RNSIM_TEST_COUNTS_MALLOC 1
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*)(const volatile void*, std::size_t),
                                                         void (*)(const volatile void*));
namespace rnsim_test {
inline void asanMallocHook(const volatile void*, std::size_t) { allocationCount()++; }
inline void asanFreeHook(const volatile void*) {}
inline const int kAsanHooksInstalled = __sanitizer_install_malloc_and_free_hooks(asanMallocHook, asanFreeHook);
}  // namespace rnsim_test
#elif defined(__GLIBC__)
#define RNSIM_TEST_COUNTS_MALLOC 1
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
void* malloc(std::size_t size) noexcept {
  rnsim_test::allocationCount()++;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) noexcept {
  rnsim_test::allocationCount()++;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  rnsim_test::allocationCount()++;
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t al, std::size_t size) noexcept {
  rnsim_test::allocationCount()++;
  return __libc_memalign(al, size);
}
int posix_memalign(void** p, std::size_t al, std::size_t size) noexcept {
  rnsim_test::allocationCount()++;
  *p = __libc_memalign(al, size);
  return *p ? 0 : 12;  // ENOMEM
}
void free(void* p) noexcept { __libc_free(p); }
}
#endif

void* operator new(std::size_t size) {
  rnsim_test::allocationCount()++;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  rnsim_test::allocationCount()++;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, std::align_val_t al) {
  rnsim_test::allocationCount()++;
  const std::size_t a = static_cast<std::size_t>(al);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

/// Number of allocations made while running f.
template <typename F>
long allocationsIn(F&& f) {
  const long before = rnsim_test::allocationCount().load();
  f();
  return rnsim_test::allocationCount().load() - before;
}
