// libFuzzer entry point: the image_compare harness (fuzz_harnesses.hpp says what the input means).
#include "fuzz/fuzz_harnesses.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    brougham::fuzz::run_image_compare_input(data, size);
    return 0;
}
