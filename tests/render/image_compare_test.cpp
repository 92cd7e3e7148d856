// The snapshot comparison: passes raster noise, fails a removed or recoloured
// axis line, a moved point, a different size; failures leave images behind.
#include "rotavg/render/image_compare.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "snapshot_cases.hpp"
#include "snapshot_check.hpp"

namespace rotavg::render::testing {
namespace {

Image blank(int w, int h, unsigned char v = 255) {
  Image im;
  im.width = w;
  im.height = h;
  im.rgb.assign(std::size_t(w) * h * 3, v);
  return im;
}

void dot(Image& im, int cx, int cy, int r, Rgb c) {
  for (int y = cy - r; y <= cy + r; ++y)
    for (int x = cx - r; x <= cx + r; ++x) {
      unsigned char* p = &im.rgb[(std::size_t(y) * im.width + x) * 3];
      p[0] = static_cast<unsigned char>(255 * c.r);
      p[1] = static_cast<unsigned char>(255 * c.g);
      p[2] = static_cast<unsigned char>(255 * c.b);
    }
}

bool near_color(const unsigned char* p, Rgb c) {
  return std::abs(p[0] - 255 * c.r) < 3 && std::abs(p[1] - 255 * c.g) < 3 &&
         std::abs(p[2] - 255 * c.b) < 3;
}

// Replaces the pixels of `from` in the 3-D area (left of the legend) by `to`;
// returns how many were replaced.
std::size_t repaint(Image& im, Rgb from, const unsigned char to[3]) {
  std::size_t n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width * 7 / 10; ++x) {
      unsigned char* p = &im.rgb[(std::size_t(y) * im.width + x) * 3];
      if (near_color(p, from)) {
        p[0] = to[0], p[1] = to[1], p[2] = to[2];
        ++n;
      }
    }
  return n;
}

TEST(ImageCompare, IdenticalImagesPass) {
  Image a = blank(64, 48);
  dot(a, 20, 20, 3, {0, 0.45, 0.7});
  const CompareResult r = compare_images(a, a);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.differing, 0u);
}

TEST(ImageCompare, OnePixelShiftIsRasterNoise) {
  Image a = blank(64, 48), b = blank(64, 48);
  dot(a, 20, 20, 3, {0, 0.45, 0.7});
  dot(b, 21, 19, 3, {0, 0.45, 0.7});
  EXPECT_TRUE(compare_images(a, b).passed);
}

TEST(ImageCompare, MovedPointFails) {
  Image a = blank(64, 48), b = blank(64, 48);
  dot(a, 20, 20, 3, {0, 0.45, 0.7});
  dot(b, 26, 20, 3, {0, 0.45, 0.7});
  CompareOptions strict;
  strict.max_differing = 10;
  const CompareResult r = compare_images(a, b, strict);
  EXPECT_FALSE(r.passed);
  EXPECT_GE(r.differing, 2u * 7 * 4);  // left and right parts of the old and new dot
}

TEST(ImageCompare, SizeMismatchFails) {
  const CompareResult r = compare_images(blank(10, 10), blank(10, 11));
  EXPECT_FALSE(r.same_size);
  EXPECT_FALSE(r.passed);
}

TEST(ImageCompare, SmallColourNoisePasses) {
  Image a = blank(32, 32), b = blank(32, 32, 240);  // 15 levels: below the threshold
  EXPECT_TRUE(compare_images(a, b).passed);
}

// The real baseline of the paper's Fig. 1 with one method's axis line removed
// or recoloured to its neighbour in the palette.
class BaselineTamper : public ::testing::Test {
 protected:
  void SetUp() override {
    baseline_ = read_png(std::string(ROTAVG_BASELINE_DIR) + "/case3-all-methods.png");
  }
  Image baseline_;
};

TEST_F(BaselineTamper, RemovedAxisLineFails) {
  Image tampered = baseline_;
  const unsigned char white[3] = {255, 255, 255};
  const std::size_t removed = repaint(tampered, method_color("eu-svd"), white);
  ASSERT_GT(removed, 150u) << "the eu-svd line should be visible in the baseline";
  const CompareResult r = compare_images(baseline_, tampered);
  EXPECT_FALSE(r.passed);
  EXPECT_GT(r.differing, removed / 3);
}

TEST_F(BaselineTamper, RecolouredAxisLineFails) {
  Image tampered = baseline_;
  const Rgb c = method_color("eu-pd");  // azure instead of blue
  const unsigned char sky[3] = {static_cast<unsigned char>(255 * c.r + 0.5),
                                static_cast<unsigned char>(255 * c.g + 0.5),
                                static_cast<unsigned char>(255 * c.b + 0.5)};
  const std::size_t recoloured = repaint(tampered, method_color("eu-svd"), sky);
  ASSERT_GT(recoloured, 150u);
  EXPECT_FALSE(compare_images(baseline_, tampered).passed);
}

TEST_F(BaselineTamper, FailureWritesActualAndDiffAndNamesThem) {
  namespace fs = std::filesystem;
  Image tampered = baseline_;
  const unsigned char white[3] = {255, 255, 255};
  repaint(tampered, method_color("rva"), white);
  const std::string out = std::string(ROTAVG_SNAPSHOT_OUTPUT_DIR) + "/tamper";
  fs::remove_all(out);
  const auto result = matches_baseline("case3-all-methods", tampered, ROTAVG_BASELINE_DIR, out);
  ASSERT_FALSE(result);
  const std::string message = result.message();
  EXPECT_NE(message.find(out + "/case3-all-methods.actual.png"), std::string::npos) << message;
  EXPECT_NE(message.find(out + "/case3-all-methods.diff.png"), std::string::npos) << message;
  ASSERT_TRUE(fs::exists(out + "/case3-all-methods.actual.png"));
  ASSERT_TRUE(fs::exists(out + "/case3-all-methods.diff.png"));
  const Image diff = read_png(out + "/case3-all-methods.diff.png");
  EXPECT_EQ(diff.width, baseline_.width);
  std::size_t red = 0;
  for (std::size_t i = 0; i < diff.rgb.size(); i += 3)
    red += diff.rgb[i] == 255 && diff.rgb[i + 1] == 0 && diff.rgb[i + 2] == 0;
  EXPECT_GT(red, 40u);
}

TEST(ImageCompare, PngRoundTrip) {
  Image a = blank(7, 5);
  dot(a, 3, 2, 1, {0.8, 0.1, 0.2});
  const std::string path = std::string(ROTAVG_SNAPSHOT_OUTPUT_DIR) + "/roundtrip.png";
  std::filesystem::create_directories(ROTAVG_SNAPSHOT_OUTPUT_DIR);
  write_png(a, path);
  const Image b = read_png(path);
  EXPECT_EQ(b.width, 7);
  EXPECT_EQ(b.height, 5);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_THROW(read_png(path + ".missing"), std::runtime_error);
}

}  // namespace
}  // namespace rotavg::render::testing
