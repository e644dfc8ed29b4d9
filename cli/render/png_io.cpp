#include "cli/render/png_io.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace climb::render {
namespace {

struct File {
    std::FILE* f = nullptr;
    ~File() {
        if (f) std::fclose(f);
    }
};

// libpng reports errors by longjmp to the png_jmpbuf (throwing through its C frames is
// not allowed); the message is kept here for the exception thrown afterwards.
void png_fail(png_structp png, png_const_charp msg) {
    auto* where = static_cast<std::string*>(png_get_error_ptr(png));
    if (where) *where = msg;
    png_longjmp(png, 1);
}

void png_warn(png_structp, png_const_charp) {}

// Writes with libpng; false and *error on failure. No C++ object with a destructor is
// created between setjmp and the calls that may longjmp.
bool write_png_file(std::FILE* f, const Image& img, std::vector<png_text>& chunks, int zlib_level, std::string* error) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error, png_fail, png_warn);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return false;
    }
    png_init_io(png, f);
    png_set_compression_level(png, zlib_level);
    // Two candidate filters per row, not libpng's five: a third of the encoding time for
    // a few per cent in size on these flat-coloured pictures.
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB | PNG_FILTER_UP);
    png_set_IHDR(png, info, img.width, img.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (!chunks.empty()) png_set_text(png, info, chunks.data(), static_cast<int>(chunks.size()));
    png_write_info(png, info);
    png_set_filler(png, 0, PNG_FILLER_AFTER);  // rows are RGBA in memory, RGB in the file
    for (int y = 0; y < img.height; ++y)
        png_write_row(png, const_cast<png_bytep>(&img.rgba[static_cast<std::size_t>(y) * img.width * 4]));
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

bool read_png_file(std::FILE* f, Image& img, TextChunks* text, std::string* error) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, error, png_fail, png_warn);
    if (!png) return false;
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        return false;
    }
    png_init_io(png, f);
    png_read_info(png, info);
    png_set_expand(png);
    png_set_strip_16(png);
    png_set_gray_to_rgb(png);
    png_set_filler(png, 0xff, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    const int w = static_cast<int>(png_get_image_width(png, info)), h = static_cast<int>(png_get_image_height(png, info));
    img.width = w;
    img.height = h;
    img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y) png_read_row(png, &img.rgba[static_cast<std::size_t>(y) * w * 4], nullptr);
    png_read_end(png, info);
    if (text) {
        png_textp t = nullptr;
        const int n = png_get_text(png, info, &t, nullptr);
        for (int i = 0; i < n; ++i) text->emplace_back(t[i].key, std::string(t[i].text, t[i].text_length));
    }
    png_destroy_read_struct(&png, &info, nullptr);
    return true;
}

}  // namespace

void write_png(const std::string& path, const Image& img, const TextChunks& text, int zlib_level) {
    const std::string tmp = path + ".tmp";
    std::vector<png_text> chunks(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        chunks[i].compression = PNG_TEXT_COMPRESSION_NONE;
        chunks[i].key = const_cast<char*>(text[i].first.c_str());
        chunks[i].text = const_cast<char*>(text[i].second.c_str());
        chunks[i].text_length = text[i].second.size();
    }
    {
        File file;
        file.f = std::fopen(tmp.c_str(), "wb");
        if (!file.f) throw std::runtime_error(tmp + ": cannot write");
        std::string error = "libpng: out of memory";
        if (!write_png_file(file.f, img, chunks, zlib_level, &error)) {
            std::fclose(file.f);
            file.f = nullptr;
            std::remove(tmp.c_str());
            throw std::runtime_error(tmp + ": " + error);
        }
        if (std::fflush(file.f) != 0) throw std::runtime_error(tmp + ": write failed");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw std::runtime_error(path + ": " + ec.message());
}

Image read_png(const std::string& path, TextChunks* text) {
    File file;
    file.f = std::fopen(path.c_str(), "rb");
    if (!file.f) throw std::runtime_error(path + ": cannot read");
    Image img;
    std::string error = "libpng: out of memory";
    if (!read_png_file(file.f, img, text, &error)) throw std::runtime_error(path + ": " + error);
    return img;
}

}  // namespace climb::render
