//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// polar_refine's command line as a function: the tool's main() calls it, and
// so do the tool tests and the command-line fuzz target, in process.
//
#ifndef FAR_POLAR_POLAR_REFINE_TOOL_H
#define FAR_POLAR_POLAR_REFINE_TOOL_H

#include <iosfwd>
#include <string>
#include <vector>

namespace far_polar {

/// \brief Runs polar_refine on a command line (`polar_refine --help` lists the
/// flags): reads the OBJ, refines it, writes the files it names.
///
/// @param[in]  args  the arguments, without the program name (argv[1..])
/// @param[out] out   what polar_refine prints on stdout (--report, --help)
/// @param[out] err   what it prints on stderr: warnings, and on failure one
///                   line "polar_refine: PROBLEM"
/// @return the exit status: 0, or 2 for a bad command line or bad input (then
///         no output file is left behind: everything is computed before the
///         first file is written, and a failed second write removes the first)
/// \note Throws nothing of its own (a far_polar::Error or other exception of
///       the library becomes status 2 and its line). No global state: calls on
///       several threads at once are safe when they write different files.
int RunPolarRefine(std::vector<std::string> const& args, std::ostream& out, std::ostream& err);

}  // namespace far_polar

#endif  // FAR_POLAR_POLAR_REFINE_TOOL_H
