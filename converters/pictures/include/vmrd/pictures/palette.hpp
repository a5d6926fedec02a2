// The colours of the project's pictures, in one place: the objects' colours (the pictures of
// annotations and the annotator's canvas), the runs' colours (training curves, comparisons) and
// the bars of `vmrd stats --plot`. Neutral inks (text, rules, backgrounds) stay with the layout
// that uses them.
//
// The colours are constexpr Bgr values (cv::Scalar is not a literal type), so that constants
// made from them in any translation unit are initialized in order; scalar() and vec3b() convert.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <cstddef>
#include <cstdint>

namespace vmrd {

// A colour as OpenCV stores it: blue, green, red, 0-255 each.
struct Bgr {
  std::uint8_t b = 0, g = 0, r = 0;
};

inline cv::Scalar scalar(Bgr c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}
inline cv::Vec3b vec3b(Bgr c) {
  return {c.b, c.g, c.r};
}

// Distinct colours for objects (Tableau-like), without red (cycles) and yellow (the annotator's
// selection). The pictures of annotations cycle through the first kAnnotationColors
// (render_object_color); the annotator's canvas, colouring classes, through all ten.
inline constexpr std::array<Bgr, 10> kObjectColors = {{
    {180, 119, 31},   // blue
    {14, 127, 255},   // orange
    {44, 160, 44},    // green
    {189, 103, 148},  // purple
    {207, 190, 23},   // cyan
    {194, 119, 227},  // pink
    {34, 189, 188},   // olive
    {75, 86, 140},    // brown
    {140, 140, 0},    // teal
    {200, 60, 200},   // magenta
}};
inline constexpr std::size_t kAnnotationColors = 8;

// The Okabe-Ito palette (colour-blind safe), for the series of training curves.
namespace okabe_ito {
inline constexpr Bgr kBlack{0, 0, 0};
inline constexpr Bgr kOrange{0, 159, 230};
inline constexpr Bgr kGreen{115, 158, 0};
inline constexpr Bgr kBlue{178, 114, 0};
inline constexpr Bgr kVermillion{0, 94, 213};
inline constexpr Bgr kPurple{167, 121, 204};
inline constexpr Bgr kSkyBlue{233, 180, 86};
}  // namespace okabe_ito

// The runs' colours in a comparison of runs, in the order the runs are given.
inline constexpr std::array<Bgr, 7> kRunColors = {
    okabe_ito::kBlue,   okabe_ito::kVermillion, okabe_ito::kGreen, okabe_ito::kOrange,
    okabe_ito::kPurple, okabe_ito::kSkyBlue,    okabe_ito::kBlack};

// The bars of `vmrd stats --plot`: a blue.
inline constexpr Bgr kBarColor{170, 90, 30};

}  // namespace vmrd
