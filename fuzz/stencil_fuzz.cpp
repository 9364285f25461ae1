//
// far_polar fuzzing -- libFuzzer entry point of the stencil-file reader (see
// stencilFuzzTarget.h, README.md).
//
#include "stencilFuzzTarget.h"

extern "C" int LLVMFuzzerTestOneInput(uint8_t const* data, size_t size) {
    return far_polar_stencil_fuzz::RunOne(data, size);
}
