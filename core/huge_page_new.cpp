// The executables' global operator new (a replaceable allocation function, C++ [new.delete]):
// malloc, plus madvise(MADV_HUGEPAGE) on every block of 8 MiB or more; and malloc's own
// heaps on huge pages too (restart_with_huge_page_heaps, below). On a VM a 4 KiB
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
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

namespace {

// glibc's malloc puts its own heaps on transparent huge pages only when told so at
// start-up (the glibc.malloc.hugetlb tunable, glibc 2.35 and later: it advises every heap
// it grows), and the operator new below advises only blocks of 8 MiB or more. A build's
// hundreds of 100 KiB to 1 MiB tables (a caster's shadow mesh) were still first touched
// 4 KiB at a time: measured on this project's VM, 38,000 faults in a 256-caster rebuild
// from the cache, 0.83 s in all, against 1,300 faults and 0.36 s with the tunable (and
// an mmap threshold of 32 MiB, so that such blocks come from those heaps). So each
// executable starts itself once more with both set, before main, unless GLIBC_TUNABLES
// names hugetlb already (a user's own choice, kept). glibc calls constructors with
// argc, argv and envp; when the restart fails, the program runs on as it is.
__attribute__((constructor)) void restart_with_huge_page_heaps(int, char** argv, char**) {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  std::string value = tunables ? tunables : "";
  if (value.find("glibc.malloc.hugetlb") != std::string::npos) return;
  if (!value.empty()) value += ':';
  value += "glibc.malloc.hugetlb=1";
  if (value.find("glibc.malloc.mmap_threshold") == std::string::npos)
    value += ":glibc.malloc.mmap_threshold=33554432";
  if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
}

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
