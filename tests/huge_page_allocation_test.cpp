// The executable's operator new (src/huge_page_allocation.cpp), linked into this binary too:
// a block of 4 MiB or more lies in a mapping advised for huge pages (the "hg" flag of
// /proc/self/smaps), a small one is left alone, and a failed allocation still calls the
// new-handler and then throws std::bad_alloc.

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <memory>
#include <new>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#define BROUGHAM_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BROUGHAM_TEST_ASAN 1
#endif
#endif

namespace {

// The VmFlags of the mapping holding `address`, or "" when /proc/self/smaps has none.
std::string vm_flags_of(const void* address) {
    std::ifstream smaps("/proc/self/smaps");
    const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(address);
    std::string line;
    bool inside = false;
    while (std::getline(smaps, line)) {
        std::uintptr_t lo = 0, hi = 0;
        char dash = 0;
        std::istringstream range(line);
        if (range >> std::hex >> lo >> dash >> hi && dash == '-' &&
            line.find(':') > line.find(' ')) {
            inside = lo <= at && at < hi;
            continue;
        }
        if (inside && line.rfind("VmFlags:", 0) == 0) return line;
    }
    return "";
}

bool has_flag(const std::string& flags, const std::string& flag) {
    std::istringstream words(flags);
    std::string word;
    while (words >> word)
        if (word == flag) return true;
    return false;
}

int handler_calls = 0;

TEST(HugePageAllocation, LargeBlocksAreAdvisedForHugePagesAndSmallOnesAreNot) {
#if defined(BROUGHAM_TEST_ASAN)
    GTEST_SKIP() << "AddressSanitizer owns operator new: the executable's is not built";
#endif
    if (vm_flags_of(&handler_calls).empty()) GTEST_SKIP() << "no /proc/self/smaps here";
    const std::size_t large = std::size_t(16) << 20;
    const std::unique_ptr<char[]> block(new char[large]);
    block[0] = block[large - 1] = 1;
    EXPECT_TRUE(has_flag(vm_flags_of(block.get() + large / 2), "hg"))
        << vm_flags_of(block.get() + large / 2);
    const std::unique_ptr<char[]> small(new char[4096]);
    EXPECT_FALSE(has_flag(vm_flags_of(small.get()), "hg")) << vm_flags_of(small.get());
}

TEST(HugePageAllocation, AFailedAllocationCallsTheNewHandlerThenThrows) {
#if defined(BROUGHAM_TEST_ASAN)
    GTEST_SKIP() << "AddressSanitizer reports an impossible allocation instead of failing it";
#endif
    handler_calls = 0;
    const std::new_handler previous = std::set_new_handler([] {
        if (++handler_calls == 2) std::set_new_handler(nullptr);
    });
    const std::size_t impossible = std::size_t(1) << 62;
    EXPECT_THROW((void)::operator new(impossible), std::bad_alloc);
    EXPECT_EQ(handler_calls, 2);
    std::set_new_handler(previous);
}

} // namespace
