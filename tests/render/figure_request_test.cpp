// A figure request written down as arguments and read back through its table
// is the same request (random requests), and every refusal names its flag.
#include "rotavg/render/figure_request.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rotavg/core/methods.hpp"

namespace rotavg::render {
namespace {

using request::Option;

template <typename T>
const T& pick(std::mt19937_64& rng, const std::vector<T>& from) {
  return from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(rng)];
}
bool coin(std::mt19937_64& rng) { return std::uniform_int_distribution<int>(0, 1)(rng) == 1; }

FigureRequest random_figure(std::mt19937_64& rng) {
  FigureRequest f;
  std::uniform_int_distribution<int> side(16, 4096);
  if (coin(rng)) f.size = std::to_string(side(rng)) + "x" + std::to_string(side(rng) / 4 + 16);
  if (coin(rng)) {
    f.methods = "";
    for (const MethodInfo& m : method_catalog())
      if (coin(rng)) f.methods += (f.methods.empty() ? "" : ",") + m.id;
    if (f.methods.empty()) f.methods = "none";
  }
  if (coin(rng)) f.view = pick<std::string>(rng, {"iso", "+x", "-x", "+y", "-y", "+z", "-z"});
  std::normal_distribution<double> n(0, 3);
  if (coin(rng)) {
    f.camera = camera_text(
        {Vec3(n(rng), n(rng), n(rng)), Vec3(n(rng), n(rng), n(rng)), Vec3(n(rng), n(rng), n(rng))});
    if (coin(rng))
      f.lens = coin(rng) ? lens_text({true, std::exp(n(rng))})
                         : lens_text({false, std::uniform_real_distribution<double>(1, 179)(rng)});
  }
  if (coin(rng)) f.title = pick<std::string>(rng, {"", "Pendulum, 5 s", "Ü -- \"q\"", "-x"});
  if (coin(rng)) f.backend = "x11";
  if (coin(rng)) f.max_points = std::uniform_int_distribution<std::size_t>(1, 1u << 30)(rng);
  return f;
}

// Reads `args` back through the table, as the command line does.
FigureRequest read_back(const std::vector<std::string>& args) {
  FigureRequest f;
  const auto& table = figure_option_table();
  for (std::size_t i = 0; i < args.size(); ++i) {
    const Option<FigureRequest>* o = request::find_option(table, args[i]);
    if (o == nullptr) throw std::invalid_argument("unknown " + args[i]);
    o->set(f, o->kind == request::OptionKind::flag ? "true" : args.at(++i));
  }
  return f;
}

TEST(FigureRequest, WrittenAndReadBackIsTheSameRequest) {
  std::mt19937_64 rng(20261222);
  for (int k = 0; k < 500; ++k) {
    const FigureRequest f = random_figure(rng);
    const std::vector<std::string> args = request::arguments(figure_option_table(), f);
    const FigureRequest g = read_back(args);
    EXPECT_EQ(g.size, f.size);
    EXPECT_EQ(g.methods, f.methods);
    EXPECT_EQ(g.view, f.view);
    EXPECT_EQ(g.camera, f.camera);
    EXPECT_EQ(g.lens, f.lens);
    EXPECT_EQ(g.title, f.title);  // '' (no title) is kept apart from no --title
    EXPECT_EQ(g.backend, f.backend);
    EXPECT_EQ(g.max_points, f.max_points);
    EXPECT_EQ(request::arguments(figure_option_table(), g), args);
  }
}

TEST(FigureRequest, CameraAndLensTextsReadBackBitForBit) {
  const Camera c{Vec3(0.1, -1.0 / 3, 1e-300), Vec3(5e7, 0, -0.0), Vec3(0, 0, 1)};
  const Camera d = parse_camera(camera_text(c));
  EXPECT_EQ(d.position, c.position);
  EXPECT_EQ(d.focal, c.focal);
  EXPECT_EQ(d.up, c.up);
  const Lens l = parse_lens(lens_text({true, 1.0 / 7}));
  EXPECT_TRUE(l.parallel);
  EXPECT_EQ(l.value, 1.0 / 7);
}

TEST(FigureRequest, EveryRefusalNamesItsFlagAndValue) {
  const std::vector<std::pair<std::string, std::string>> bad{{"--size", "12x900"},
                                                             {"--size", "1600"},
                                                             {"--size", "8192x8192"},
                                                             {"--methods", "ri-xx"},
                                                             {"--view", "top"},
                                                             {"--camera", "1,2,3"},
                                                             {"--camera", "1,2,3,4,5,6,7,8,nan"},
                                                             {"--lens", "fisheye:3"},
                                                             {"--lens", "perspective:180"},
                                                             {"--lens", "parallel:0"},
                                                             {"--title", "a\x01"},
                                                             {"--backend", "gl"},
                                                             {"--max-points", "0"},
                                                             {"--max-points", "1e5"}};
  for (const auto& [flag, value] : bad) {
    const Option<FigureRequest>* o = request::find_option(figure_option_table(), flag);
    ASSERT_NE(o, nullptr) << flag;
    FigureRequest f;
    try {
      o->set(f, value);
      ADD_FAILURE() << flag << " " << value << " was taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(flag, 0), 0u) << e.what();
    }
    EXPECT_EQ(request::arguments(figure_option_table(), f), std::vector<std::string>{})
        << flag << ": a refused value left the request changed";
  }
}

}  // namespace
}  // namespace rotavg::render
