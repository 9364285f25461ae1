//
// far_polar fuzzing -- libFuzzer entry point (see fuzzTarget.h, README.md).
//
#include "fuzzTarget.h"

extern "C" int LLVMFuzzerTestOneInput(uint8_t const* data, size_t size) {
    return far_polar_fuzz::RunOne(data, size);
}
