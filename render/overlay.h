// The text overlay (time, rope length, compensation error), drawn into the finished RGB(A)
// frame on the CPU with a built-in 5x7 bitmap font. Why not GL text: no Debian-packaged
// GL text library works in an OSMesa core-profile context without a window system
// (FTGL and GLUT's bitmap fonts need the legacy fixed-function pipeline), and a few
// hundred pixels of text cost nothing next to the 3D frame.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/scene.h"

namespace heavesim::render {

struct Rgb8 {
  uint8_t r = 255, g = 255, b = 255;
};

/// Width in pixels of `text` at an integer scale (6 * scale per character).
int TextWidthPx(const std::string& text, int scale);

/// Draws ASCII text (32..126; others as '?') with its top-left corner at (x, y) into a
/// top-down RGB or RGBA buffer (told apart by its size); pixels outside the frame are clipped.
void DrawText(std::vector<uint8_t>& pixels, int width, int height, int x, int y, int scale, const std::string& text,
              Rgb8 colour);

/// Darkens a rectangle (alpha 0..1 of black) behind the text so it reads on sky and sea.
void ShadeRect(std::vector<uint8_t>& pixels, int width, int height, int x, int y, int w, int h, float alpha);

/// The lines the overlay shows for a snapshot, e.g. "t = 12.34 s".
std::vector<std::string> OverlayLines(const SceneSnapshot& scene);

/// Draws OverlayLines in the top-left corner, scaled with the frame height.
void DrawOverlay(std::vector<uint8_t>& pixels, int width, int height, const SceneSnapshot& scene);

}  // namespace heavesim::render
