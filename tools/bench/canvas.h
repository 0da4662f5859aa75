// Plots for the bench tools, drawn into our own image buffer and written as PNG.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rcvsim/hud/hud.h"
#include "rcvsim/render/image.h"

namespace rcvsim::bench {

/// An image to draw plots into: filled rectangles, lines and HUD text.
struct Canvas {
  Image image;
  Canvas(int w, int h) : image{w, h, std::vector<uint8_t>(size_t(w) * h * 4, 255)} {}
  void dot(int x, int y, uint32_t c) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    uint8_t* p = image.at(x, y);
    p[0] = c & 0xff, p[1] = c >> 8 & 0xff, p[2] = c >> 16 & 0xff, p[3] = 255;
  }
  void fill(float x0, float y0, float x1, float y1, uint32_t c) {
    for (int y = int(y0); y < int(std::ceil(y1)); ++y)
      for (int x = int(x0); x < int(std::ceil(x1)); ++x) dot(x, y, c);
  }
  // a line `width` px thick; `dash` > 0 draws `dash` px on, `dash` px off
  void line(float x0, float y0, float x1, float y1, uint32_t c, int width, int dash = 0) {
    const int steps = int(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= steps; ++i) {
      if (dash > 0 && (i / dash) % 2) continue;
      const float t = float(i) / float(steps);
      const float x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0);
      fill(x - width / 2.0f, y - width / 2.0f, x + width / 2.0f, y + width / 2.0f, c);
    }
  }
  void text(const std::string& s, float x, float y, uint32_t c, float scale = 2) {
    std::vector<HudQuad> quads;
    appendText(quads, s, x, y, scale, c);
    for (const HudQuad& q : quads) fill(q.x0, q.y0, q.x1, q.y1, c);
  }
};

}  // namespace rcvsim::bench
