#pragma once
// The figures of figure_plots.h as pictures, drawn on the CPU (no GL
// context needed): lines with anti-aliased edges, stb_easy_font text (the
// pictures' font, screen_text.h), white background. `scale` multiplies the
// 720 x 440 figure (2: 1440 x 880, sharp on slides).
#include "render/gl/image.h"
#include "render/view/figure_plots.h"

namespace vdt::render {

Image linePlotImage(const SvgPlot& plot, int scale = 2);
Image histogramImage(const SvgHistogram& histogram, int scale = 2);

} // namespace vdt::render
