//
// far_polar fuzzing -- libFuzzer entry point of the polar_refine command line
// (see cliFuzzTarget.h, README.md).
//
#include "cliFuzzTarget.h"

extern "C" int LLVMFuzzerTestOneInput(uint8_t const* data, size_t size) {
    return far_polar_cli_fuzz::RunOne(data, size);
}
