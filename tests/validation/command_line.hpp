// The command lines of the validation programs: an option's value and comma lists.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace rotavg::validation {

// The value after option argv[i] (i moves to it), or exit 2 naming `program` and the option.
inline std::string option_value(const char* program, int argc, char** argv, int& i) {
  if (i + 1 >= argc) {
    std::fprintf(stderr, "%s: %s needs a value\n", program, argv[i]);
    std::exit(2);
  }
  return argv[++i];
}

// "1,2,3" as values of T.
template <class T>
std::vector<T> parse_list(const std::string& text) {
  std::vector<T> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::stringstream v(item);
    T x{};
    v >> x;
    out.push_back(x);
  }
  return out;
}

}  // namespace rotavg::validation
