// Data sets of the paper's four test cases (Sharf, Wolf & Rubin 2010, Section 4).
// Random draws use std::mt19937_64 bits and our own normal sampler, so a seed
// gives the same data on every platform (std::normal_distribution does not).
// A parameter outside its range (below) throws GeneratorParameterError.
#pragma once

#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/markers.hpp"
#include "rotavg/core/rotation_set.hpp"

namespace rotavg {

// The generators' parameter ranges, as validate() checks them and `rotavg generate --help`
// states them. Beyond them the sets are rounding or overflow (NaN rotations), and larger
// counts exhaust memory: at 10^7, `rotavg generate pendulum-markers --format trc` peaks at
// 4.5 GB and 73 s, case2 at 0.3 GB (measured).
inline constexpr int kMaxGeneratedCount = 10'000'000;  // case1/case2 rotations, pendulum frames
inline constexpr double kMaxGeneratorAngle = 1e6;      // |angle| and sigma, rad: the readers' limit
inline constexpr double kMinFrameRate = 1e-3, kMaxFrameRate = 1e6;  // Hz
inline constexpr double kMaxGeneratorFrequency = 1e6;               // swing and spring, Hz
inline constexpr double kMaxDecayTime = 1e12;                       // s
inline constexpr double kMaxGeneratorLength = 1000.0;  // rod, spring amplitude, noise, m
inline constexpr double kMinAxisLength = 1e-6;         // the hinge axis before normalising

// A parameter outside its range. `parameter` is the option of `rotavg generate` without
// "--" (theta, frames, rod-length), `value` the value as text, `requirement` "must be ...".
class GeneratorParameterError : public std::invalid_argument {
 public:
  GeneratorParameterError(const std::string& generator, const std::string& parameter,
                          const std::string& value, const std::string& requirement)
      : std::invalid_argument(generator + ": " + parameter + " " + value + ": " + requirement),
        parameter(parameter),
        value(value),
        requirement(requirement) {}
  std::string parameter, value, requirement;
};

// Standard normal deviates by Marsaglia's polar method on mt19937_64 bits.
class NormalSampler {
 public:
  explicit NormalSampler(std::uint64_t seed) : rng_(seed) {}
  double operator()();
  Vec3 vec3(double sigma) {  // three independent N(0, sigma^2) components x, y, z
    const double x = (*this)(), y = (*this)(), z = (*this)();
    return sigma * Vec3(x, y, z);
  }
  double uniform();  // in [0, 1), 53 random bits

 private:
  std::mt19937_64 rng_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// Test case 1 (Section 4.2): n rotations through theta about
// n_i = [sin a cos b_i, sin a sin b_i, cos a], b_i = 2 (i - 1) pi / n.
// The paper: n = 50, theta = pi/4, alpha = pi/3.
RotationSet generate_case1(int n = 50, double theta = kPi / 4.0, double alpha = kPi / 3.0);
// count in [1, kMaxGeneratedCount], |theta| and |alpha| <= kMaxGeneratorAngle.
void validate_case1(int n, double theta, double alpha);

// Test case 2 (Section 4.3): R_i = Rbar exp(phi_i x), phi_i ~ N(0, sigma^2 I),
// Rbar = exp(mean_rotvec x). The defaults are the paper's (and the bundled
// case2.csv, `rotavg generate case2`, the GUI's sample).
Vec3 case2_default_mean();  // pi/5 [1, 1, 1] / sqrt(3)
struct Case2Options {
  int count = 100;
  double sigma = 0.2;
  Vec3 mean_rotvec = case2_default_mean();
  std::uint64_t seed = 1;
};
// count as case 1's, sigma in [0, kMaxGeneratorAngle], each |mean component| <= kMaxGeneratorAngle.
void validate(const Case2Options& options);
RotationSet generate_case2(const Case2Options& options = {});
RotationSet generate_case2(int n, double sigma, const Vec3& mean_rotvec, std::uint64_t seed);

// Test case 3 (Section 4.4): pi/3 about x, pi/2 about y, pi about z.
RotationSet generate_case3();

// Test case 4 (Section 4.5) simulated: a rod swinging about a hinge axis with
// a mass on springs that also oscillates along the rod; five markers on the
// mass are measured in the lab frame with Gaussian noise at `rate_hz`, and each
// frame's rotation (relative to the rest pose) is recovered by a least-squares
// rigid fit. Angle: offset + amplitude exp(-t / decay) cos(2 pi f t + phase).
struct PendulumOptions {
  std::uint64_t seed = 1;
  int frames = 4000;
  double rate_hz = 500.0;
  Vec3 hinge_axis{0.06137, -0.99338, -0.09713};  // the paper's result; normalised on use
  double amplitude_rad = 0.6;
  double offset_rad = 0.032;   // small positive offset: about 2090 of 4000 angles > 0
  double frequency_hz = 0.75;  // 6 full swings in 8 s
  double phase_rad = 0.0;
  double decay_time_s = 15.0;
  double rod_length_m = 0.5;         // hinge to the mass at rest
  double spring_amplitude_m = 0.01;  // oscillation of the mass along the rod
  double spring_frequency_hz = 3.1;
  double marker_noise_m = 0.0005;  // standard deviation of each coordinate
  bool positive_only = true;       // keep frames with positive angle (the paper's half)
};
// frames as case 1's count, rate in [kMinFrameRate, kMaxFrameRate], axis components within
// kMaxGeneratorAngle and its length >= kMinAxisLength, angles as case 1's, frequencies in
// [0, kMaxGeneratorFrequency], decay in (0, kMaxDecayTime], rod length in
// (0, kMaxGeneratorLength], spring amplitude and noise in [0, kMaxGeneratorLength].
void validate(const PendulumOptions& options);
// Times (frame / rate, seconds) in `times` and, as text, in `labels`.
RotationSet generate_pendulum(const PendulumOptions& options = {});
// The full capture (both halves, every frame): the defaults with positive_only = false,
// the bundled pendulum-full.csv and `rotavg generate pendulum-full`.
PendulumOptions pendulum_full_options();

// Test case 4's capture itself: the five markers of the pendulum above as a
// marker file would hold them (mm, `rate_hz`, Gaussian noise), with one
// marker missing in about `gap_fraction` of the frames. Labels M1..M5.
struct PendulumMarkerOptions {
  PendulumOptions pendulum;
  double gap_fraction = 0.03;
};
void validate(const PendulumMarkerOptions& options);  // the pendulum's, gap_fraction in [0, 1]
MarkerTrajectories generate_pendulum_markers(const PendulumMarkerOptions& options = {});

// Least-squares proper rotation R minimising sum |R (p_k - pbar) - (y_k - ybar)|^2
// (Kabsch / Horn, by SVD with the det = +1 correction). Needs >= 3 points.
Quat fit_rigid_rotation(const std::vector<Vec3>& reference, const std::vector<Vec3>& measured);

// The last check of every generator before it returns, so that nothing non-finite is
// written: every quaternion finite and unit, every weight and time finite (a set), every
// visible position and every time finite (a capture). Throws std::runtime_error naming
// `generator` and the first bad sample.
void check_generated(const RotationSet& set, const std::string& generator);
void check_generated(const MarkerTrajectories& capture, const std::string& generator);

}  // namespace rotavg
