#include "cli/render/image.h"

#include <algorithm>
#include <cmath>

namespace climb::render {

Rgba mix(Rgba a, Rgba b, double t) {
    t = std::clamp(t, 0.0, 1.0);
    auto m = [t](std::uint8_t x, std::uint8_t y) {
        return static_cast<std::uint8_t>(std::lround(x + (static_cast<double>(y) - x) * t));
    };
    return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), m(a.a, b.a)};
}

void Image::blend(int x, int y, Rgba c, double coverage) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    const int a = static_cast<int>(std::lround(c.a * std::clamp(coverage, 0.0, 1.0)));
    if (a == 0) return;
    std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    // Integer blend with rounding: the same bytes everywhere.
    p[0] = static_cast<std::uint8_t>((c.r * a + p[0] * (255 - a) + 127) / 255);
    p[1] = static_cast<std::uint8_t>((c.g * a + p[1] * (255 - a) + 127) / 255);
    p[2] = static_cast<std::uint8_t>((c.b * a + p[2] * (255 - a) + 127) / 255);
    p[3] = 255;
}

Image downsample(const Image& src, int factor) {
    if (factor <= 1) return src;
    Image out(src.width / factor, src.height / factor);
    if (factor == 2) {
        // The common case, unrolled: two source rows per output row.
        const std::size_t stride = static_cast<std::size_t>(src.width) * 4;
        for (int y = 0; y < out.height; ++y) {
            const std::uint8_t* a = &src.rgba[static_cast<std::size_t>(2 * y) * stride];
            const std::uint8_t* b = a + stride;
            std::uint8_t* q = &out.rgba[static_cast<std::size_t>(y) * out.width * 4];
            for (int x = 0; x < out.width; ++x, a += 8, b += 8, q += 4)
                for (int c = 0; c < 4; ++c) q[c] = static_cast<std::uint8_t>((a[c] + a[c + 4] + b[c] + b[c + 4] + 2) >> 2);
        }
        return out;
    }
    const unsigned n = static_cast<unsigned>(factor * factor);
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            unsigned sum[4] = {0, 0, 0, 0};
            for (int dy = 0; dy < factor; ++dy) {
                const std::uint8_t* p = &src.rgba[((static_cast<std::size_t>(y) * factor + dy) * src.width + x * factor) * 4];
                for (int dx = 0; dx < factor * 4; ++dx) sum[dx & 3] += p[dx];
            }
            std::uint8_t* q = &out.rgba[(static_cast<std::size_t>(y) * out.width + x) * 4];
            for (int c = 0; c < 4; ++c) q[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
        }
    }
    return out;
}

}  // namespace climb::render
