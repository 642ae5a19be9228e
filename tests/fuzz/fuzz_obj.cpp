// libFuzzer entry point: the obj harness (fuzz_harnesses.hpp says what the input means).
#include "fuzz/fuzz_harnesses.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    brougham::fuzz::run_obj_input(data, size);
    return 0;
}
