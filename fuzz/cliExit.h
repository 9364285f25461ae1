//
// far_polar fuzzing -- force-included into the command-line target's copy of
// far_polar/tools/polar_refine.cpp (fuzz/CMakeLists.txt): its std::exit()
// becomes an exception, so that a failing command line ends one fuzz input
// instead of the fuzzing process (its main() is renamed polar_refine_main).
//
#ifndef FAR_POLAR_FUZZ_CLI_EXIT_H
#define FAR_POLAR_FUZZ_CLI_EXIT_H

#include "cliExitType.h"

#include <cstdlib>  // before the macro below: its declarations keep their names

namespace std {
[[noreturn]] inline void far_polar_cli_exit(int code) {
    throw far_polar_cli_fuzz::Exit{code};
}
}  // namespace std

#define exit far_polar_cli_exit

#endif
