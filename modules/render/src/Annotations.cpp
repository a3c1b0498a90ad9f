#include "flowlens/render/Annotations.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <map>

namespace flowlens::render {
namespace {

// 5 x 7 glyphs, one row a number whose bit 4 is the leftmost pixel.
using Glyph = std::array<std::uint8_t, 7>;
const std::map<char, Glyph>& font() {
  static const std::map<char, Glyph> glyphs{
      {'0', {14, 17, 19, 21, 25, 17, 14}}, {'1', {4, 12, 4, 4, 4, 4, 14}},
      {'2', {14, 17, 1, 2, 4, 8, 31}},     {'3', {30, 1, 1, 14, 1, 1, 30}},
      {'4', {2, 6, 10, 18, 31, 2, 2}},     {'5', {31, 16, 30, 1, 1, 17, 14}},
      {'6', {6, 8, 16, 30, 17, 17, 14}},   {'7', {31, 1, 2, 4, 8, 8, 8}},
      {'8', {14, 17, 17, 14, 17, 17, 14}}, {'9', {14, 17, 17, 15, 1, 2, 12}},
      {'.', {0, 0, 0, 0, 0, 12, 12}},      {'-', {0, 0, 0, 31, 0, 0, 0}},
      {'/', {1, 1, 2, 4, 8, 16, 16}},      {':', {0, 12, 12, 0, 12, 12, 0}},
      {'(', {2, 4, 8, 8, 8, 4, 2}},        {')', {8, 4, 2, 2, 2, 4, 8}},
      {'=', {0, 0, 31, 0, 31, 0, 0}},      {',', {0, 0, 0, 0, 12, 4, 8}},
      {'A', {14, 17, 17, 31, 17, 17, 17}}, {'I', {14, 4, 4, 4, 4, 4, 14}},
      {'L', {16, 16, 16, 16, 16, 16, 31}}, {'P', {30, 17, 17, 30, 16, 16, 16}},
      {'R', {30, 17, 17, 30, 20, 18, 17}}, {'S', {15, 16, 16, 14, 1, 1, 30}},
      {'a', {0, 0, 14, 1, 15, 17, 15}},    {'c', {0, 0, 14, 16, 16, 17, 14}},
      {'e', {0, 0, 14, 17, 31, 16, 14}},   {'f', {6, 9, 8, 28, 8, 8, 8}},
      {'m', {0, 0, 26, 21, 21, 17, 17}},   {'r', {0, 0, 22, 25, 16, 16, 16}},
      {'s', {0, 0, 15, 16, 14, 1, 30}},    {'t', {8, 8, 28, 8, 8, 9, 6}},
  };
  return glyphs;
}

constexpr int kScale = 2;  // screen pixels per font pixel
constexpr int kGlyphWidth = 6 * kScale, kGlyphHeight = 7 * kScale;
constexpr int kMargin = 12;

class Canvas {
 public:
  Canvas(RgbaImage& image, glm::vec3 ink) : image_(image), ink_(ink) {}
  void pixel(int x, int y, glm::vec3 colour) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
    auto* p = &image_.pixels[4 * (std::size_t(y) * image_.width + x)];
    for (int c = 0; c < 3; ++c)
      p[c] = static_cast<std::uint8_t>(std::clamp(colour[c], 0.0f, 1.0f) * 255.0f + 0.5f);
    p[3] = 255;
  }
  void line(glm::vec2 a, glm::vec2 b, glm::vec3 colour, int thickness = 2) {
    const int steps = static_cast<int>(std::ceil(glm::length(b - a))) + 1;
    for (int s = 0; s <= steps; ++s) {
      const glm::vec2 p = a + (b - a) * (float(s) / float(steps));
      for (int dy = 0; dy < thickness; ++dy)
        for (int dx = 0; dx < thickness; ++dx)
          pixel(static_cast<int>(p.x) + dx, static_cast<int>(p.y) + dy, colour);
    }
  }
  // Text with its top left corner at (x, y); returns its width.
  int text(int x, int y, const std::string& s, glm::vec3 colour) {
    int cx = x;
    for (std::size_t i = 0; i < s.size(); ++i) {
      // A two-byte UTF-8 character of U+0080-U+00BF takes one cell; "·" (U+00B7) is drawn as a
      // centred dot, the others as blanks.
      if (static_cast<unsigned char>(s[i]) == 0xC2 && i + 1 < s.size()) {
        if (static_cast<unsigned char>(s[++i]) != 0xB7) {
          cx += kGlyphWidth;
          continue;
        }
        for (int dy = 0; dy < kScale; ++dy)
          for (int dx = 0; dx < kScale; ++dx)
            pixel(cx + 2 * kScale + dx, y + 3 * kScale + dy, colour);
      } else if (const auto g = font().find(s[i]); g != font().end()) {
        for (int row = 0; row < 7; ++row)
          for (int col = 0; col < 5; ++col)
            if (g->second[static_cast<std::size_t>(row)] & (16 >> col))
              for (int dy = 0; dy < kScale; ++dy)
                for (int dx = 0; dx < kScale; ++dx)
                  pixel(cx + col * kScale + dx, y + row * kScale + dy, colour);
      }
      cx += kGlyphWidth;
    }
    return cx - x;
  }
  glm::vec3 ink() const { return ink_; }

 private:
  RgbaImage& image_;
  glm::vec3 ink_;
};

int textWidth(const std::string& s) {
  int n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    n += 1;
    if (static_cast<unsigned char>(s[i]) == 0xC2) ++i;
  }
  return n * kGlyphWidth;
}

std::string formatted(double value) {
  char text[32];
  std::snprintf(text, sizeof text, std::abs(value) >= 10.0 ? "%.0f" : "%.1f", value);
  return text;
}

void drawTriad(Canvas& canvas, const Camera& camera, int height) {
  const glm::vec2 origin(kMargin + 34, height - kMargin - 34);
  constexpr float kLength = 30.0f;
  const struct {
    glm::vec3 axis;
    char name;
    glm::vec3 colour;
  } axes[] = {{{1, 0, 0}, 'L', {0.85f, 0.15f, 0.15f}},
              {{0, 1, 0}, 'P', {0.10f, 0.60f, 0.15f}},
              {{0, 0, 1}, 'S', {0.15f, 0.30f, 0.90f}}};
  for (const auto& a : axes) {
    // The axis as the image shows it: right and up components (y grows downwards).
    const glm::vec2 d(glm::dot(a.axis, camera.imageRight()), -glm::dot(a.axis, camera.imageUp()));
    const glm::vec2 tip = origin + kLength * d;
    canvas.line(origin, tip, a.colour);
    // An axis pointing at the viewer or away shows as a dot: its letter sits beside the origin.
    const glm::vec2 label =
        glm::length(d) > 0.3f ? origin + (kLength + 9.0f) * d : origin + glm::vec2(-16.0f, 0.0f);
    canvas.text(static_cast<int>(label.x) - kGlyphWidth / 2,
                static_cast<int>(label.y) - kGlyphHeight / 2, std::string(1, a.name), a.colour);
  }
}

}  // namespace

glm::vec3 scalarColour(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  return t < 0.5f ? glm::mix(kScalarLowColour, kScalarMiddleColour, 2.0f * t)
                  : glm::mix(kScalarMiddleColour, kScalarHighColour, 2.0f * t - 1.0f);
}

double scaleBarMm(double mmPerPixel, int width) {
  const double most = 0.2 * width * mmPerPixel;
  double best = 1.0;
  for (double decade = 1.0; decade <= 1e4; decade *= 10.0)
    for (double m : {1.0, 2.0, 5.0})
      if (m * decade <= most) best = m * decade;
  return best;
}

void annotateImage(RgbaImage& image, const Camera& camera, const ImageAnnotations& a,
                   const glm::vec3& background) {
  const float luminance = 0.3f * background.r + 0.59f * background.g + 0.11f * background.b;
  Canvas canvas(image, luminance > 0.5f ? glm::vec3(0.1f) : glm::vec3(0.95f));
  drawTriad(canvas, camera, image.height);
  // The scale bar, at the target's depth.
  const double mmPerPixel = camera.mmPerPixelAt(camera.targetLps, float(image.height));
  const double mm = scaleBarMm(mmPerPixel, image.width);
  const int length = static_cast<int>(std::lround(mm / mmPerPixel));
  const int right = image.width - kMargin, y = image.height - kMargin - 4;
  canvas.line({float(right - length), float(y)}, {float(right), float(y)}, canvas.ink(), 3);
  for (int x : {right - length, right})
    canvas.line({float(x), float(y - 6)}, {float(x), float(y + 2)}, canvas.ink(), 2);
  const std::string scale = formatted(mm) + " mm";
  canvas.text(right - length / 2 - textWidth(scale) / 2, y - 8 - kGlyphHeight, scale, canvas.ink());
  if (!a.timeLabel.empty()) canvas.text(kMargin, kMargin, a.timeLabel, canvas.ink());
  if (a.legend) {
    constexpr int kBarWidth = 120, kBarHeight = 12;
    const int x0 = image.width - kMargin - kBarWidth, y0 = kMargin;
    for (int x = 0; x < kBarWidth; ++x)
      for (int yy = 0; yy < kBarHeight; ++yy)
        canvas.pixel(x0 + x, y0 + yy, scalarColour(float(x) / float(kBarWidth - 1)));
    const std::string low = formatted(a.legend->low), high = formatted(a.legend->high);
    canvas.text(x0, y0 + kBarHeight + 4, low, canvas.ink());
    canvas.text(x0 + kBarWidth - textWidth(high), y0 + kBarHeight + 4, high, canvas.ink());
    canvas.text(x0 + kBarWidth / 2 - textWidth(a.legend->unit) / 2,
                y0 + kBarHeight + 6 + kGlyphHeight, a.legend->unit, canvas.ink());
  }
}

}  // namespace flowlens::render
