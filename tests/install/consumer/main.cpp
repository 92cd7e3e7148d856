// Averages the rotations of a file (or the paper's test case 3) with the
// installed rotavg::core and prints each method's id, status and angle.
#include <cstdio>

#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/methods.hpp"

int main(int argc, char** argv) {
  const rotavg::RotationSet set =
      argc > 1 ? rotavg::io::read_rotations(argv[1]).set : rotavg::generate_case3();
  const std::vector<std::string> ids = rotavg::parse_method_list("all");  // the averages
  for (const auto& r : rotavg::average_all(ids, set))
    std::printf("%s %s %.6f\n", r.id.c_str(), rotavg::to_string(r.status),
                Eigen::AngleAxisd(r.rotation).angle());
  std::printf("rotavg %s: %zu rotations\n", ROTAVG_VERSION, set.size());
  return 0;
}
