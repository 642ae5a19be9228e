// libFuzzer entry point: the png_texture harness (fuzz_harnesses.hpp says what the input means).
#include "fuzz/fuzz_harnesses.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    brougham::fuzz::run_png_texture_input(data, size);
    return 0;
}
