//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
#ifndef FAR_POLAR_ERROR_H
#define FAR_POLAR_ERROR_H

#include <stdexcept>
#include <string>

namespace far_polar {

/// \brief The one exception type far_polar throws for bad input or misuse.
///
/// The message is a single line. Errors tied to an input file carry its path
/// and line (1-based; 0 when the problem is not on one line), formatted as
/// "PATH:LINE: problem".
class Error : public std::runtime_error {
public:
    /// \brief An error with a message of its own (not tied to a file).
    /// @param message the whole message (what() returns it)
    explicit Error(std::string const& message) : std::runtime_error(message) {}

    /// \brief An error located in a file (line 0: the file as a whole).
    /// @param path the file (GetPath())
    /// @param line its 1-based line, or 0 (GetLine())
    /// @param problem what is wrong; what() is "PATH:LINE: problem"
    Error(std::string const& path, int line, std::string const& problem)
        : std::runtime_error(format(path, line, problem)), _path(path), _line(line) {}

    /// \brief The file the error refers to (empty when none).
    std::string const& GetPath() const { return _path; }

    /// \brief The 1-based line in GetPath(), 0 when not on one line.
    int GetLine() const { return _line; }

private:
    static std::string format(std::string const& path, int line, std::string const& problem) {
        std::string s = path;
        if (line > 0)
            s += ":" + std::to_string(line);
        return s + ": " + problem;
    }
    std::string _path;
    int _line = 0;
};

}  // namespace far_polar

/// \brief Throws far_polar::Error naming the source location when \p cond fails.
#define FAR_POLAR_CHECK(cond, msg)                                              \
    do {                                                                        \
        if (!(cond))                                                            \
            throw ::far_polar::Error(std::string(msg) + " (" + __FILE__ + ":" + \
                                     std::to_string(__LINE__) + ")");           \
    } while (0)

#endif  // FAR_POLAR_ERROR_H
