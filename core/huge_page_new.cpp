// The executables' global operator new (a replaceable allocation function, C++ [new.delete]):
// malloc, plus madvise(MADV_HUGEPAGE) on every block of 8 MiB or more. On a VM a 4 KiB
// page fault costs microseconds, and a 1M-triangle build first-touches about 300 MB
// (the shadow mesh alone is 120 MB): measured on this project's 2-core VM, with the
// kernel's default THP mode ("madvise") that took about half of `meshprep build`'s
// time. Huge pages cut those faults 512-fold. Compiled into each CLI, never into the
// libraries, so programs that link wedgebake keep their own allocator. Sanitizer builds
// keep the sanitizer's allocator: it replaces every form of new and delete, and mixing
// ours with its aligned and nothrow forms is an alloc-dealloc mismatch.
#if defined(__SANITIZE_ADDRESS__)
#define WEDGE_SANITIZED_ALLOCATOR 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WEDGE_SANITIZED_ALLOCATOR 1
#endif
#endif

#ifndef WEDGE_SANITIZED_ALLOCATOR
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePageMinimum = std::size_t{8} << 20;
constexpr std::uintptr_t kPage = 4096;

void* allocate(std::size_t size) {
  void* block = std::malloc(size == 0 ? 1 : size);
  if (block == nullptr) throw std::bad_alloc();
  if (size >= kHugePageMinimum) {
    // The advice covers the whole pages inside the block; the kernel backs the 2 MiB
    // aligned stretches of them with huge pages on first touch.
    const auto begin = (reinterpret_cast<std::uintptr_t>(block) + kPage - 1) & ~(kPage - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(block) + size) & ~(kPage - 1);
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
  return block;
}

}  // namespace

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void operator delete(void* block) noexcept { std::free(block); }
void operator delete[](void* block) noexcept { std::free(block); }
void operator delete(void* block, std::size_t) noexcept { std::free(block); }
void operator delete[](void* block, std::size_t) noexcept { std::free(block); }

#endif  // WEDGE_SANITIZED_ALLOCATOR
