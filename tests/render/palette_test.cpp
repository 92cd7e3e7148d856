// Every method colour is readable on the figure's white background and the
// set stays apart for colour-blind readers (issue 27: ri-trim's yellow, eu-pd's
// sky blue and rva's orange were 1.3:1 to 2.3:1 on white).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "rotavg/core/methods.hpp"
#include "rotavg/render/scene.hpp"

namespace rotavg::render {
namespace {

using Vec3 = std::array<double, 3>;

// sRGB to linear light (IEC 61966-2-1).
Vec3 linear(const Rgb& c) {
  const auto f = [](double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  return {f(c.r), f(c.g), f(c.b)};
}

double luminance(const Vec3& l) { return 0.2126 * l[0] + 0.7152 * l[1] + 0.0722 * l[2]; }

// WCAG 2.1's contrast ratio against white (the figure's background).
double contrast_on_white(const Rgb& c) { return 1.05 / (luminance(linear(c)) + 0.05); }

// Machado, Oliveira & Fernandes (2009), severity 1, on linear RGB.
using Matrix = std::array<Vec3, 3>;
const Matrix kNormal{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
const Matrix kDeutan{{{0.367322, 0.860646, -0.227968},
                      {0.280085, 0.672501, 0.047413},
                      {-0.011820, 0.042940, 0.968881}}};
const Matrix kProtan{{{0.152286, 1.052583, -0.204868},
                      {0.114503, 0.786281, 0.099216},
                      {-0.003882, -0.048116, 1.051998}}};
const Matrix kTritan{{{1.255528, -0.076749, -0.178779},
                      {-0.078411, 0.930809, 0.147602},
                      {0.004733, 0.691367, 0.303900}}};

// CIELAB (D65) of a colour as seen through `m`.
Vec3 lab(const Rgb& c, const Matrix& m) {
  const Vec3 l = linear(c);
  Vec3 s;
  for (int i = 0; i < 3; ++i)
    s[i] = std::clamp(m[i][0] * l[0] + m[i][1] * l[1] + m[i][2] * l[2], 0.0, 1.0);
  const double x = (0.4124 * s[0] + 0.3576 * s[1] + 0.1805 * s[2]) / 0.95047;
  const double y = 0.2126 * s[0] + 0.7152 * s[1] + 0.0722 * s[2];
  const double z = (0.0193 * s[0] + 0.1192 * s[1] + 0.9505 * s[2]) / 1.08883;
  const auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

double delta_e(const Vec3& a, const Vec3& b) {  // CIE76
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

std::vector<std::string> coloured_ids() {
  std::vector<std::string> ids;
  for (const MethodInfo& m : method_catalog()) ids.push_back(m.id);
  return ids;
}

TEST(Palette, EveryMethodColourHasContrastThreeToOneOnWhite) {
  // WCAG 2.1's 3:1 for graphics: a marker, an axis line, a legend swatch.
  for (const std::string& id : coloured_ids())
    EXPECT_GE(contrast_on_white(method_color(id)), 3.0) << id;
}

TEST(Palette, MethodColoursStayApartForColourBlindReaders) {
  // ΔE76 of 15 is well past "clearly different" (about 10) for the small
  // markers and thin lines of the figure; the Okabe-Ito pairs kept (eu-svd's
  // blue and ri-m's green under tritanopia) are 17.
  constexpr double kMinDeltaE = 15.0;
  const std::vector<std::string> ids = coloured_ids();
  const std::pair<const char*, const Matrix*> visions[] = {{"normal", &kNormal},
                                                           {"deuteranopia", &kDeutan},
                                                           {"protanopia", &kProtan},
                                                           {"tritanopia", &kTritan}};
  for (const auto& [vision, m] : visions)
    for (std::size_t i = 0; i < ids.size(); ++i)
      for (std::size_t j = i + 1; j < ids.size(); ++j)
        EXPECT_GE(delta_e(lab(method_color(ids[i]), *m), lab(method_color(ids[j]), *m)), kMinDeltaE)
            << ids[i] << " and " << ids[j] << " under " << vision;
}

TEST(Palette, TheCheckSeesTheOldLightColours) {
  // The measure itself: Okabe-Ito's yellow, sky blue and orange fail it.
  EXPECT_LT(contrast_on_white({0xF0 / 255.0, 0xE4 / 255.0, 0x42 / 255.0}), 1.4);
  EXPECT_LT(contrast_on_white({0x56 / 255.0, 0xB4 / 255.0, 0xE9 / 255.0}), 2.4);
  EXPECT_LT(contrast_on_white({0xE6 / 255.0, 0x9F / 255.0, 0x00 / 255.0}), 2.4);
}

}  // namespace
}  // namespace rotavg::render
