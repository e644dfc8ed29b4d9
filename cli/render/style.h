// The picture's colours and the one place that says what they mean (README "Climb
// images"); the pixel tests check against these.
#pragma once

#include "cli/render/image.h"

namespace climb::render {

inline const Rgba kPanelColor = rgb(0xffffff);      // outside the wall
inline const Rgba kWallColor = rgb(0xf6f4ee);       // the wall where W is flat (far from every hold)
inline const Rgba kWellColor = rgb(0xd9b877);       // the deepest well of the wall
// The heat map: depth N - W on the wall's scale (field.h FieldScale), 0 light to 1 dark.
inline Rgba field_color(double t) { return mix(kWallColor, kWellColor, t < 0 ? 0.0 : t > 1 ? 1.0 : t); }
inline const Rgba kContourColor = rgb(0xa88a5c, 170);
inline const Rgba kBodyColor = rgb(0x3a3a3a);       // links several limbs share (torso, pelvis)
inline const Rgba kGoalColor = rgb(0x1b7a3a);
inline const Rgba kFailColor = rgb(0xb3261e);
inline const Rgba kTextColor = rgb(0x202020);
inline const Rgba kMutedText = rgb(0x606060);

// Holds: light and small = poor, dark and large = good (stability in (0, 1]).
inline Rgba stability_color(double s) { return mix(rgb(0xc5ccd3), rgb(0x1d2733), s); }
inline double stability_radius(double s) { return 3.5 + 6.5 * s; }  // px at scale 1

// Limbs, Okabe-Ito (colour-blind safe), then more for robots with more limbs.
inline Rgba limb_color(int k) {
    static const unsigned c[] = {0x0072b2, 0xd55e00, 0x009e73, 0xcc79a7, 0xe69f00, 0x56b4e9, 0x8c564b, 0x7f7f7f};
    return rgb(c[static_cast<unsigned>(k) % 8]);
}

}  // namespace climb::render
