// An 8-bit RGBA image, rows top to bottom, and colours: what every stage hands on.
#pragma once

#include <cstdint>
#include <vector>

namespace climb::render {

struct Rgba {
    std::uint8_t r = 0, g = 0, b = 0, a = 255;
    bool operator==(const Rgba& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
};

inline Rgba rgb(unsigned hex, std::uint8_t alpha = 255) {
    return {static_cast<std::uint8_t>(hex >> 16), static_cast<std::uint8_t>(hex >> 8), static_cast<std::uint8_t>(hex), alpha};
}

// a + (b - a) t, t in [0, 1], channel by channel (alpha too).
Rgba mix(Rgba a, Rgba b, double t);

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
    Rgba at(int x, int y) const {
        const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
        return {p[0], p[1], p[2], p[3]};
    }
    // Blends `c` (its alpha times `coverage` in [0, 1]) over the pixel; outside: nothing.
    void blend(int x, int y, Rgba c, double coverage);
};

// Box filter: each output pixel is the mean of a factor x factor block (exact integer
// rounding, so the result is the same on every machine).
Image downsample(const Image& src, int factor);

}  // namespace climb::render
