//
// far_polar -- Bi-3 C^2 polar subdivision on OpenSubdiv Far.
//
// OpenSubdiv Far's error callback, shared between far_polar and its host.
//
#ifndef FAR_POLAR_FAR_ERRORS_H
#define FAR_POLAR_FAR_ERRORS_H

#include <opensubdiv/far/error.h>

namespace far_polar {

/// \brief A host's callback for Far's errors (Far::ErrorCallbackFunc).
using FarErrorCallback = OpenSubdiv::Far::ErrorCallbackFunc;

/// \brief Registers the host application's callback for OpenSubdiv Far's
/// errors (pass nullptr to remove it).
///
/// Far has one process-wide error callback (Far::SetErrorCallback()) and no
/// way to read it back. far_polar puts FarErrorHandler() there once, when the
/// library is loaded (static initialization), and never calls
/// Far::SetErrorCallback() again. FarErrorHandler() then sorts every message:
///  - an error of a Far call far_polar makes (building a Far::TopologyRefiner
///    for a level) is kept, on the thread that made the call, and becomes the
///    reason in the far_polar::Error that call throws: far_polar prints
///    nothing and forwards nothing;
///  - any other error (the host's own Far calls, on any thread) goes to the
///    callback registered here or, when there is none, is printed on stdout as
///    Far prints it without a callback ("Error: message").
///
/// A host that uses Far itself registers its callback here rather than with
/// Far::SetErrorCallback(). A host that does call Far::SetErrorCallback()
/// takes the slot from far_polar (far_polar does not take it back): its
/// callback then also receives far_polar's rejections, and far_polar's Error
/// messages lose Far's reason ("OpenSubdiv Far rejected the mesh topology"
/// only); Far::SetErrorCallback(far_polar::FarErrorHandler) restores the
/// sorting above.
///
/// @param callback  the host's callback, or nullptr
/// \note Safe to call from any thread at any time (an atomic store); the
///       callback can be called on any thread that makes a Far call, so it
///       must be thread-safe itself. Far's warnings
///       (Far::SetWarningCallback()) are left alone.
void SetFarErrorCallback(FarErrorCallback callback);

/// \brief The callback registered with SetFarErrorCallback() (nullptr: none).
FarErrorCallback GetFarErrorCallback();

/// \brief far_polar's Far::ErrorCallbackFunc (see SetFarErrorCallback()).
/// @param type     Far's error type
/// @param message  Far's message (may be null)
void FarErrorHandler(OpenSubdiv::Far::ErrorType type, char const* message);

}  // namespace far_polar

#endif  // FAR_POLAR_FAR_ERRORS_H
