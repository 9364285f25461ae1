//
// far_polar osd_viewer -- RGBA images and PNG files (libpng).
//
#include "pngImage.h"
#include "glApi.h"

#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace far_polar {
namespace viewer {

Image ReadFramebuffer(int width, int height) {
    Image img;
    img.width = width;
    img.height = height;
    std::vector<uint8_t> raw(size_t(width) * height * 4);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
    img.rgba.resize(raw.size());
    size_t row = size_t(width) * 4;
    for (int y = 0; y < height; ++y)
        std::memcpy(&img.rgba[y * row], &raw[(height - 1 - y) * row], row);
    return img;
}

Image Downsample(Image const& image, int factor) {
    if (factor <= 1)
        return image;
    Image out;
    out.width = image.width / factor;
    out.height = image.height / factor;
    out.rgba.resize(size_t(out.width) * out.height * 4);
    int const n = factor * factor;
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < 4; ++c) {
                int sum = 0;
                for (int j = 0; j < factor; ++j)
                    for (int i = 0; i < factor; ++i)
                        sum +=
                            image.rgba[(size_t(y * factor + j) * image.width + x * factor + i) * 4 +
                                       c];
                out.rgba[(size_t(y) * out.width + x) * 4 + c] = uint8_t((sum + n / 2) / n);
            }
    return out;
}

namespace {

void pngError(png_structp png, png_const_charp msg) {
    *static_cast<std::string*>(png_get_error_ptr(png)) = msg;
    png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}

// Writes with libpng's setjmp error handling kept in one function without C++ objects
// whose destructors a longjmp would skip.
bool writePngFile(FILE* f, Image const& image, std::string* error) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, pngError, pngWarning);
    if (!png)
        return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB_ALPHA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y)
        png_write_row(png, const_cast<png_bytep>(&image.rgba[size_t(y) * image.width * 4]));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

void WritePng(std::string const& path, Image const& image) {
    if (image.width <= 0 || image.height <= 0)
        throw std::runtime_error(path + ": empty image");
    Image opaque = image;
    for (size_t i = 3; i < opaque.rgba.size(); i += 4)
        opaque.rgba[i] = 255;
    std::string tmp = path + ".tmpXXXXXX";
    std::vector<char> name(tmp.begin(), tmp.end());
    name.push_back('\0');
    int fd = mkstemp(name.data());
    if (fd < 0)
        throw std::runtime_error(path + ": cannot create file");
    fchmod(fd, 0644);  // mkstemp creates 0600; a picture should be readable
    FILE* f = fdopen(fd, "wb");
    std::string error = "write failed";
    bool ok = f && writePngFile(f, opaque, &error);
    if (f)
        ok = (std::fclose(f) == 0) && ok;
    if (!ok || std::rename(name.data(), path.c_str()) != 0) {
        std::remove(name.data());
        throw std::runtime_error(path + ": " + error);
    }
}

Image ReadPng(std::string const& path) {
    png_image pimg;
    std::memset(&pimg, 0, sizeof pimg);
    pimg.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&pimg, path.c_str()))
        throw std::runtime_error(path + ": " + pimg.message);
    pimg.format = PNG_FORMAT_RGBA;
    Image img;
    img.width = int(pimg.width);
    img.height = int(pimg.height);
    img.rgba.resize(PNG_IMAGE_SIZE(pimg));
    if (!png_image_finish_read(&pimg, nullptr, img.rgba.data(), 0, nullptr)) {
        std::string msg = pimg.message;
        png_image_free(&pimg);
        throw std::runtime_error(path + ": " + msg);
    }
    return img;
}

}  // namespace viewer
}  // namespace far_polar
