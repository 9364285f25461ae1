//
// far_polar fuzzing -- what polar_refine's exit(code) throws in the
// command-line fuzz target (cliExit.h, cliFuzzTarget.h).
//
#ifndef FAR_POLAR_FUZZ_CLI_EXIT_TYPE_H
#define FAR_POLAR_FUZZ_CLI_EXIT_TYPE_H

namespace far_polar_cli_fuzz {
/// The exit status polar_refine asked for.
struct Exit {
    int code;
};
}  // namespace far_polar_cli_fuzz

#endif
