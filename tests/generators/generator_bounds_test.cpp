// Issue 23: every generator parameter has a range (validate(), generators.hpp). Outside it
// a GeneratorParameterError names the parameter as `rotavg generate` spells it; at its
// edges the sets are finite and unit; and check_generated refuses a non-finite set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "rotavg/core/generators.hpp"

namespace rotavg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::nan("");

// The parameter an out-of-range value of `run` is blamed on ("" when it is accepted).
std::string blamed(const std::function<void()>& run) {
  try {
    run();
  } catch (const GeneratorParameterError& e) {
    const std::string tail = e.parameter + " " + e.value + ": " + e.requirement;
    const std::string what = e.what();
    EXPECT_EQ(what.substr(what.size() - std::min(what.size(), tail.size())), tail);
    EXPECT_EQ(e.requirement.rfind("must be ", 0), 0u) << what;
    return e.parameter;
  }
  return "";
}

using PendulumField = std::function<void(PendulumOptions&, double)>;

struct PendulumParameter {
  const char* name;
  PendulumField set;
  std::vector<double> bad, edges;  // out of range; at the limits, accepted
};

std::vector<PendulumParameter> pendulum_parameters() {
  const double a = kMaxGeneratorAngle, len = kMaxGeneratorLength, f = kMaxGeneratorFrequency;
  const std::vector<double> huge = {kInf, -kInf, kNaN, 1e300, -1e300};
  auto with = [&](std::vector<double> extra) {
    extra.insert(extra.end(), huge.begin(), huge.end());
    return extra;
  };
  return {
      {"frames",
       [](PendulumOptions& o, double v) { o.frames = static_cast<int>(v); },
       {0, -1, kMaxGeneratedCount + 1.0},
       {1}},
      {"rate",
       [](PendulumOptions& o, double v) { o.rate_hz = v; },
       with({0, -1, kMinFrameRate / 2, kMaxFrameRate * 2}),
       {kMinFrameRate, kMaxFrameRate}},
      {"axis",
       [](PendulumOptions& o, double v) { o.hinge_axis = Vec3(0.5, v, 0); },
       with({2 * a}),
       {a, -a}},
      {"axis",
       [](PendulumOptions& o, double v) { o.hinge_axis = Vec3(v, 0, 0); },
       {0, kMinAxisLength / 2},
       {2 * kMinAxisLength}},
      {"amplitude",
       [](PendulumOptions& o, double v) { o.amplitude_rad = v; },
       with({2 * a}),
       {a, -a}},
      {"offset", [](PendulumOptions& o, double v) { o.offset_rad = v; }, with({-2 * a}), {a, -a}},
      {"frequency",
       [](PendulumOptions& o, double v) { o.frequency_hz = v; },
       with({-1, 2 * f}),
       {0, f}},
      {"phase", [](PendulumOptions& o, double v) { o.phase_rad = v; }, with({2 * a}), {a, -a}},
      {"decay",
       [](PendulumOptions& o, double v) { o.decay_time_s = v; },
       with({0, -1, 2 * kMaxDecayTime}),
       {1e-300, kMaxDecayTime}},
      {"rod-length",
       [](PendulumOptions& o, double v) { o.rod_length_m = v; },
       with({0, -1, 2 * len}),
       {1e-300, len}},
      {"spring-amplitude",
       [](PendulumOptions& o, double v) { o.spring_amplitude_m = v; },
       with({-1, 2 * len}),
       {0, len}},
      {"spring-frequency",
       [](PendulumOptions& o, double v) { o.spring_frequency_hz = v; },
       with({-1, 2 * f}),
       {0, f}},
      {"noise",
       [](PendulumOptions& o, double v) { o.marker_noise_m = v; },
       with({-1, 2 * len}),
       {0, len}},
  };
}

TEST(GeneratorBounds, EveryPendulumParameterIsBoundedAndNamed) {
  for (const PendulumParameter& p : pendulum_parameters()) {
    for (const double v : p.bad) {
      PendulumOptions o;
      o.frames = 20;
      p.set(o, v);
      EXPECT_EQ(blamed([&] { generate_pendulum(o); }), p.name) << p.name << " " << v;
      PendulumMarkerOptions m;
      m.pendulum = o;
      EXPECT_EQ(blamed([&] { generate_pendulum_markers(m); }), p.name) << p.name << " " << v;
    }
    for (const double v : p.edges) {  // accepted, and finite (check_generated passes)
      PendulumOptions o;
      o.frames = 20;
      o.positive_only = false;
      p.set(o, v);
      RotationSet set;
      EXPECT_NO_THROW(set = generate_pendulum(o)) << p.name << " " << v;
      EXPECT_EQ(set.size(), static_cast<std::size_t>(o.frames)) << p.name << " " << v;
      PendulumMarkerOptions m;
      m.pendulum = o;
      EXPECT_NO_THROW(generate_pendulum_markers(m)) << p.name << " " << v;
    }
  }
  for (const double gaps : {-0.1, 1.1, kNaN, kInf}) {
    PendulumMarkerOptions m;
    m.gap_fraction = gaps;
    EXPECT_EQ(blamed([&] { generate_pendulum_markers(m); }), "gaps") << gaps;
  }
}

TEST(GeneratorBounds, CasesOneAndTwoAreBoundedAndNamed) {
  const double a = kMaxGeneratorAngle;
  for (const double v : {kInf, -kInf, kNaN, 1e300, -1e300, 2 * a}) {
    EXPECT_EQ(blamed([&] { generate_case1(5, v, 1.0); }), "theta") << v;
    EXPECT_EQ(blamed([&] { generate_case1(5, 1.0, v); }), "alpha") << v;
    EXPECT_EQ(blamed([&] { generate_case2(5, v, Vec3::Zero(), 1); }), "sigma") << v;
    EXPECT_EQ(blamed([&] { generate_case2(5, 0.2, Vec3(0, 0, v), 1); }), "mean") << v;
  }
  EXPECT_EQ(blamed([&] { generate_case2(5, -0.1, Vec3::Zero(), 1); }), "sigma");
  for (const int n : {0, -1, kMaxGeneratedCount + 1}) {
    EXPECT_EQ(blamed([&] { generate_case1(n, 1.0, 1.0); }), "count") << n;
    EXPECT_EQ(blamed([&] { generate_case2(n, 0.2, Vec3::Zero(), 1); }), "count") << n;
  }
  // The edges: accepted, finite and unit (check_generated passes).
  EXPECT_EQ(generate_case1(4, a, -a).size(), 4u);
  EXPECT_EQ(generate_case2(4, a, Vec3(a, -a, a), 1).size(), 4u);
  EXPECT_EQ(generate_case2(4, 0, Vec3::Zero(), 1).size(), 4u);
}

TEST(GeneratorBounds, TheMessageNamesParameterValueAndRange) {
  try {
    generate_case1(5, 1e300, 1.0);
    FAIL() << "no throw";
  } catch (const GeneratorParameterError& e) {
    EXPECT_STREQ(e.what(),
                 "case1: theta 1e+300: must be a finite angle with |theta| <= 1000000 rad");
    EXPECT_EQ(e.value, "1e+300");
  }
  PendulumOptions o;
  o.frequency_hz = kInf;
  try {
    generate_pendulum(o);
    FAIL() << "no throw";
  } catch (const GeneratorParameterError& e) {
    EXPECT_EQ(e.parameter, "frequency");
    EXPECT_EQ(e.requirement, "must be finite, from 0 to 1000000 Hz");
  }
  // Still a std::invalid_argument, as before: exit code 2 wherever it is caught.
  EXPECT_THROW(generate_case1(0, 1, 1), std::invalid_argument);
}

TEST(GeneratorBounds, CheckGeneratedRefusesNonFiniteSets) {
  const RotationSet good = generate_case2(4, 0.2, Vec3::Zero(), 1);
  EXPECT_NO_THROW(check_generated(good, "test"));
  const std::vector<std::function<void(RotationSet&)>> spoil = {
      [](RotationSet& s) { s.rotations[2].w() = std::nan(""); },
      [](RotationSet& s) { s.rotations[2].coeffs() *= 1.01; },  // not unit
      [](RotationSet& s) { s.rotations[2].coeffs().setZero(); },
      [](RotationSet& s) { s.weights.assign(s.size(), 1.0), s.weights[2] = kInf; },
      [](RotationSet& s) { s.times.assign(s.size(), 0.0), s.times[2] = kNaN; }};
  for (const auto& change : spoil) {
    RotationSet s = good;
    change(s);
    try {
      check_generated(s, "test");
      ADD_FAILURE() << "not refused";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("test: generated a non-finite", 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find("at sample 3"), std::string::npos) << e.what();
    }
  }
  PendulumMarkerOptions m;
  m.pendulum.frames = 10;
  MarkerTrajectories capture = generate_pendulum_markers(m);
  EXPECT_NO_THROW(check_generated(capture, "test"));
  capture.visible[7] = 0;
  capture.positions[7] = Vec3(kNaN, 0, 0);  // a gap: its position is not data
  EXPECT_NO_THROW(check_generated(capture, "test"));
  capture.visible[8] = 1;
  capture.positions[8] = Vec3(0, kInf, 0);
  EXPECT_THROW(check_generated(capture, "test"), std::runtime_error);
  capture.positions[8] = Vec3::Zero();
  capture.time[9] = kNaN;
  EXPECT_THROW(check_generated(capture, "test"), std::runtime_error);
}

}  // namespace
}  // namespace rotavg
