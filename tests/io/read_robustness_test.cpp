// Whatever the bytes, the reader returns unit rotations or throws InputError.
#include <random>

#include "io_test_util.hpp"
#include "rotavg/core/angles.hpp"

namespace {

// Parses and checks the outcome; returns whether it parsed.
bool parses_cleanly(const std::string& text, const rotavg::io::ReadOptions& o) {
  try {
    const auto r = rotavg::io::parse_rotations(text, "fuzz", o);
    EXPECT_GT(r.set.size(), 0u);
    for (const auto& q : r.set.rotations) {
      EXPECT_NEAR(q.norm(), 1.0, 1e-9) << text;
    }
    if (r.set.weighted()) {
      EXPECT_EQ(r.set.weights.size(), r.set.size());
    }
    if (!r.set.labels.empty()) {
      EXPECT_EQ(r.set.labels.size(), r.set.size());
    }
    EXPECT_LE(r.warnings.size(), 8u);
    return true;
  } catch (const rotavg::io::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("fuzz", 0), 0u);
    EXPECT_GE(e.line, 0);
    EXPECT_GE(e.column, 0);
    return false;
  }
}

std::vector<rotavg::io::ReadOptions> option_sets() {
  std::vector<rotavg::io::ReadOptions> sets(6);
  sets[1].format = "quat-xyzw";
  sets[2].format = "matrix";
  sets[2].orthonormalize = true;
  sets[3].format = "euler-ZYZ";
  sets[3].degrees = true;
  sets[4].weights_column = "2";
  sets[4].label_column = "1";
  sets[5].format = "axis-angle";
  sets[5].weights_column = "weight";
  return sets;
}

TEST(ReadRobustness, RandomBytes) {
  std::mt19937_64 rng(2024);
  const std::string alphabet = "0123456789.,+-eE \t\n\r#\"nanifxyzqwr";
  int parsed = 0;
  for (int iter = 0; iter < 4000; ++iter) {
    const std::size_t len = rng() % 300;
    std::string text;
    const bool raw = iter % 4 == 0;  // any byte at all
    for (std::size_t i = 0; i < len; ++i) {
      text += raw ? static_cast<char>(rng() & 0xFF) : alphabet[rng() % alphabet.size()];
    }
    for (const auto& o : option_sets()) parsed += parses_cleanly(text, o);
  }
  SUCCEED() << parsed << " random inputs parsed";
}

TEST(ReadRobustness, MutatedValidFiles) {
  std::mt19937_64 rng(7);
  const std::vector<std::string> seeds = {
      "qw,qx,qy,qz,weight,label\n1,0,0,0,1,a\n0.5,0.5,0.5,0.5,2,b\n",
      "r11 r12 r13 r21 r22 r23 r31 r32 r33\n1 0 0 0 1 0 0 0 1\n0 -1 0 1 0 0 0 0 1\n",
      "ax\tay\taz\tangle\n0\t0\t1\t3.14159\n1\t1\t1\t0.5\n",
      "# c\nrx,ry,rz # trailing\n0.1,0.2,0.3\n\"1e-3\",2,3\n"};
  int parsed = 0;
  for (int iter = 0; iter < 20000; ++iter) {
    std::string text = seeds[iter % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits && !text.empty(); ++k) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 4) {
        case 0:
          text[at] = static_cast<char>(rng() & 0xFF);
          break;
        case 1:
          text.erase(at, 1 + rng() % 3);
          break;
        case 2:
          text.insert(at, 1, "0,.\n\t #\"e-"[rng() % 10]);
          break;
        default:
          text.insert(at, text.substr(rng() % text.size(), rng() % 8));
      }
    }
    parsed += parses_cleanly(text, {});
    parsed += parses_cleanly(text, option_sets()[static_cast<std::size_t>(iter) % 6]);
  }
  EXPECT_GT(parsed, 0);  // some mutations stay valid: the loop reaches the converters
}

}  // namespace
