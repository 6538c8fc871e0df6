// Counts every global operator new, so a test can assert that a block of code does not
// allocate (catches Eigen temporaries as well as std containers). Include in one
// translation unit per test executable.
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
