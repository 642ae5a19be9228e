// The brougham executable's global operator new: the standard one (malloc, std::bad_alloc when
// it fails), and for a block of at least 4 MiB, advice that the kernel back the block's whole
// 2 MiB pages with transparent huge pages (madvise MADV_HUGEPAGE) before anything touches them.
//
// Why: a large scene's load and first frame touch hundreds of MB of fresh memory (the OBJ's
// text, tinyobjloader's arrays, the set-up records, the images), and on a virtual machine each
// first touch of a 4 KiB page is a fault costing microseconds, which came to a third of the
// 1M-triangle grid's whole `render` (bench/RESULTS.md, run 10). glibc gives a block that large
// a mapping of its own, so the advice reaches only that block, and a kernel whose huge pages
// are off, or only on request ("madvise"), ignores it or takes it; nothing depends on it but
// time. The library leaves allocation to the program; this is the CLI's choice.
//
// Not under AddressSanitizer, which replaces operator new itself and pairs it with its own
// operator delete.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#include <sys/mman.h>

#if defined(__SANITIZE_ADDRESS__)
#define BROUGHAM_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BROUGHAM_ASAN 1
#endif
#endif

#if !defined(BROUGHAM_ASAN)

namespace {

constexpr std::size_t huge_page = std::size_t(2) << 20;
constexpr std::size_t advised_from = 2 * huge_page;

void advise_huge_pages(void* block, std::size_t bytes) {
    const std::uintptr_t start = reinterpret_cast<std::uintptr_t>(block);
    const std::uintptr_t first = (start + huge_page - 1) & ~std::uintptr_t(huge_page - 1);
    const std::uintptr_t last = (start + bytes) & ~std::uintptr_t(huge_page - 1);
    if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

} // namespace

// The default operator new[] and the nothrow forms call this one, and the default operator
// delete frees with std::free: the pair stays matched. Like the standard one, a failed
// allocation calls the new-handler, if one is set, and tries again.
void* operator new(std::size_t bytes) {
    for (;;) {
        if (void* block = std::malloc(bytes != 0 ? bytes : 1)) {
            if (bytes >= advised_from) advise_huge_pages(block, bytes);
            return block;
        }
        const std::new_handler handler = std::get_new_handler();
        if (!handler) throw std::bad_alloc();
        handler();
    }
}

#endif
