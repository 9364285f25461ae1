//
// far_polar osd_viewer -- RGBA images and PNG files (libpng).
//
#ifndef FAR_POLAR_VIEWER_PNG_IMAGE_H
#define FAR_POLAR_VIEWER_PNG_IMAGE_H

#include <cstdint>
#include <string>
#include <vector>

namespace far_polar {
namespace viewer {

/// \brief 8-bit RGBA pixels, top row first.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba;  ///< 4 * width * height bytes
};

/// \brief Reads the current GL framebuffer (bottom-up) into a top-down image.
Image ReadFramebuffer(int width, int height);

/// \brief Box-filters \p image down by an integer \p factor (supersampling).
Image Downsample(Image const& image, int factor);

/// \brief Writes \p image as an RGB PNG, atomically (temporary file in the same
/// folder, then rename), so a failure never leaves a partial file at \p path.
/// \note Throws std::runtime_error when the file cannot be written.
void WritePng(std::string const& path, Image const& image);

/// \brief Reads a PNG into RGBA (any bit depth/colour type libpng expands).
/// \note Throws std::runtime_error for an unreadable or malformed file.
Image ReadPng(std::string const& path);

}  // namespace viewer
}  // namespace far_polar

#endif  // FAR_POLAR_VIEWER_PNG_IMAGE_H
