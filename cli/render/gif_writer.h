// Animated GIF through giflib: one fixed 6x7x6 colour cube (a deterministic palette, no
// per-run quantisation), the NETSCAPE2.0 loop extension, a delay per frame.
#pragma once

#include <string>

#include "cli/render/image.h"

namespace climb::render {

class GifWriter {
public:
    // Throws std::runtime_error naming the file. The file appears under `path` on close().
    GifWriter(const std::string& path, int width, int height);
    ~GifWriter();  // closes if not closed (and then forgets errors)
    GifWriter(const GifWriter&) = delete;
    GifWriter& operator=(const GifWriter&) = delete;

    // `delay_cs`: how long the frame shows, in hundredths of a second. Size must match.
    void add(const Image& frame, int delay_cs);
    void close();

private:
    void* gif_ = nullptr;  // GifFileType*, kept out of the header
    std::string path_, tmp_;
    int width_, height_;
};

// Palette index of a colour (nearest level per channel of the 6x7x6 cube).
int gif_palette_index(Rgba c);

}  // namespace climb::render
