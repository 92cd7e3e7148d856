// The crosses over the samples flagged as outliers (issue 11): a shape of its
// own over the cloud, of one size on screen at any zoom, in the legend and in
// vector export, off with show_outliers, and thinned when there are thousands.
// Issue 29: they never hide the data (an open centre, sized with the points) and
// are thinned with the cloud, the count in the legend.
#include "outlier_crosses.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <utility>

#include "pixels_of.hpp"
#include "rotavg/core/outliers.hpp"
#include "rotavg/render/snapshot.hpp"
#include "svg_check.hpp"
#include "test_support/read_file.hpp"

namespace rotavg::render {
namespace {

std::size_t pixels_of(const Image& im, Rgb c) { return testing::pixels_of(im, c, 60); }

// 400 samples within a few degrees of a rotation, and `far` planted 60-120 deg away.
RotationSet with_far_samples(int far) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.03);
  RotationSet set;
  for (int i = 0; i < 400; ++i)
    set.rotations.push_back(quat_from_rotvec(Vec3(0.5 + g(rng), g(rng), g(rng))));
  for (int k = 0; k < far; ++k)
    set.rotations.push_back(quat_from_rotvec(
        (1.0 + 0.1 * (k % 10)) * Vec3(std::cos(0.7 * k), std::sin(0.7 * k), 0.4).normalized()));
  return set;
}

// n rotation vectors of a Gaussian cloud of `sigma` rad per axis, every one flagged.
std::pair<RotationSet, OutlierFlags> flagged_cloud(int n, double sigma, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  RotationSet set;
  for (int i = 0; i < n; ++i)
    set.rotations.push_back(quat_from_rotvec(Vec3(g(rng), g(rng), g(rng))));
  OutlierFlags flags;
  flags.method = "ri-trim";
  flags.flagged.assign(set.size(), 1);
  flags.count = set.size();
  return {set, flags};
}

SceneOptions bare() {
  SceneOptions o;
  o.color_by = ColorBy::none;
  o.show_legend = o.show_note = o.show_axes = o.show_grid = false;
  o.show_ball = false;
  return o;
}

TEST(OutlierCrosses, FlaggedSamplesAreCrossedAndOnlyWhileShown) {
  const RotationSet set = with_far_samples(6);
  const OutlierFlags flags = flag_outliers(set, 0.01);
  ASSERT_GE(flags.count, 6u);  // the planted ones at least
  ASSERT_LE(flags.count, 12u);
  Scene scene;
  scene.set_data(set, {});
  scene.set_outliers(flags);
  SceneOptions o = bare();
  scene.set_options(o);
  const Image crossed = render_image(scene, 400, 300);
  EXPECT_EQ(scene.outliers_crossed(), flags.count);
  // Four arms of about 1 x 4 px each per cross, less where they overlap.
  EXPECT_GT(pixels_of(crossed, detail::outlier_color()), 8 * flags.count);
  o.show_outliers = false;
  scene.set_options(o);
  const Image plain = render_image(scene, 400, 300);
  EXPECT_EQ(scene.outliers_crossed(), 0u);
  EXPECT_EQ(pixels_of(plain, detail::outlier_color()), 0u);
  // New data: no flags of the old.
  o.show_outliers = true;
  scene.set_data(set, {});
  scene.set_options(o);
  render_image(scene, 400, 300);
  EXPECT_EQ(scene.outliers_crossed(), 0u);
}

TEST(OutlierCrosses, FlagsOfAnotherSetAreRefused) {
  const RotationSet set = with_far_samples(2);
  Scene scene;
  scene.set_data(set, {});
  OutlierFlags flags = flag_outliers(set, 0.01);
  flags.flagged.pop_back();
  EXPECT_THROW(scene.set_outliers(flags), std::invalid_argument);
}

// A cross keeps its size on screen as the camera closes in (a world-sized
// glyph would grow with the zoom and cover what the user zoomed in on).
TEST(OutlierCrosses, ACrossKeepsItsScreenSizeAtAnyZoom) {
  RotationSet set;
  set.rotations = {quat_from_rotvec(Vec3(0.3, 0, 0)), quat_from_rotvec(Vec3(0.31, 0, 0))};
  OutlierFlags flags;
  flags.method = "ri-trim";
  flags.flagged = {1, 0};
  flags.count = 1;
  Scene scene;
  scene.set_data(set, {});
  scene.set_outliers(flags);
  scene.set_options(bare());
  std::vector<std::size_t> seen;
  for (double distance : {2.0, 0.2}) {
    scene.set_camera(Vec3(0.3, -distance, 0), Vec3(0.3, 0, 0), Vec3(0, 0, 1));
    seen.push_back(pixels_of(render_image(scene, 400, 300), detail::outlier_color()));
  }
  ASSERT_GT(seen[0], 10u);
  EXPECT_LT(std::abs(double(seen[1]) - double(seen[0])), 0.3 * double(seen[0]))
      << seen[0] << " crimson pixels from afar, " << seen[1] << " close up";
}

std::string export_svg(const Scene& scene, const std::string& name) {
  const std::string dir = std::string(ROTAVG_SNAPSHOT_OUTPUT_DIR) + "/crosses";
  std::filesystem::create_directories(dir);
  export_figure(scene, FigureFormat::svg, 800, 600, dir + "/" + name);
  EXPECT_TRUE(render_test::well_formed_svg_file(dir + "/" + name));
  return rotavg::test_support::read_file(dir + "/" + name);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(OutlierCrosses, TheLegendAndTheVectorFigureHaveThem) {
  const RotationSet set = with_far_samples(6);
  const OutlierFlags flags = flag_outliers(set, 0.01);
  Scene scene;
  scene.set_data(set, {});
  scene.set_outliers(flags);
  SceneOptions o;
  o.color_by = ColorBy::none;
  scene.set_options(o);
  const std::string svg = export_svg(scene, "crossed.svg");
  EXPECT_NE(svg.find(">" + std::to_string(flags.count) + " outliers, crossed</text>"),
            std::string::npos);
  EXPECT_NE(svg.find(">Outliers: Mahalanobis distance"), std::string::npos);  // wrapped
  EXPECT_NE(svg.find("0.01"), std::string::npos);
  // Four arms per cross and the legend's swatch, in the crosses' colour.
  EXPECT_EQ(count(svg, "rgb(204,0,51)"), 4 * flags.count + 1);
}

TEST(OutlierCrosses, ThousandsAreThinnedAndTheLegendSaysSo) {
  auto [set, flags] = flagged_cloud(12000, 0.5, 8);
  Scene scene;
  scene.set_data(set, {});
  scene.set_outliers(flags);
  SceneOptions o;
  o.color_by = ColorBy::none;
  scene.set_options(o);
  const std::string svg = export_svg(scene, "thinned.svg");
  EXPECT_EQ(scene.outliers_crossed(), 4000u);  // every 3rd
  EXPECT_NE(svg.find(">12000 outliers, 4000 crossed</text>"), std::string::npos);
  // Thinned with the cloud: a figure of at most 1000 points crosses every 12th.
  o.max_points = 1000;
  scene.set_options(o);
  const std::string thin = export_svg(scene, "thinned-cloud.svg");
  EXPECT_EQ(scene.outliers_crossed(), 1000u);
  EXPECT_NE(thin.find(">12000 outliers, 1000 crossed</text>"), std::string::npos);
  EXPECT_EQ(count(thin, "rgb(204,0,51)"), 4 * 1000 + 1);
  // A few flags are all crossed, however thin the cloud.
  flags.flagged.assign(set.size(), 0);
  for (int i = 0; i < 30; ++i) flags.flagged[i * 397] = 1;
  flags.count = 30;
  scene.set_outliers(flags);
  o.max_points = 100;
  scene.set_options(o);
  EXPECT_EQ(scene.outliers_crossed(), 30u);
}

// The crosses never hide the data (issue 29): a dense cloud, every sample flagged, keeps
// most of its points in sight (a solid crimson disc before), at point sizes 4 and 12, and
// the point under a lone cross is drawn whole.
TEST(OutlierCrosses, NeverHideThePoints) {
  const auto [set, flags] = flagged_cloud(3000, 0.15, 5);
  Scene scene;
  scene.set_data(set, {});
  for (const double size : {4.0, 12.0}) {
    SceneOptions o = bare();
    o.point_size = size;
    o.show_outliers = false;
    scene.set_options(o);
    scene.set_outliers(flags);
    const std::size_t plain = pixels_of(render_image(scene, 400, 300), cloud_color());
    o.show_outliers = true;
    scene.set_options(o);
    const Image crossed_image = render_image(scene, 400, 300);
    const std::size_t crossed = pixels_of(crossed_image, cloud_color());
    ASSERT_GT(plain, 1000u) << size;
    EXPECT_GT(double(crossed), 0.6 * double(plain)) << "point size " << size;
    EXPECT_GT(pixels_of(crossed_image, detail::outlier_color()), 1000u) << size;
  }
  RotationSet one;
  one.rotations = {quat_from_rotvec(Vec3(0.3, 0, 0))};
  OutlierFlags lone;
  lone.method = "ri-trim";
  lone.flagged = {1};
  lone.count = 1;
  scene.set_data(one, {});
  SceneOptions o = bare();
  o.point_size = 12;
  o.show_outliers = false;
  scene.set_options(o);
  scene.set_outliers(lone);
  const std::size_t alone = pixels_of(render_image(scene, 400, 300), cloud_color());
  o.show_outliers = true;
  scene.set_options(o);
  EXPECT_EQ(pixels_of(render_image(scene, 400, 300), cloud_color()), alone);
}

}  // namespace
}  // namespace rotavg::render
