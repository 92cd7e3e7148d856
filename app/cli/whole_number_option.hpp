// Whole-number options (seeds, counts) for every command. CLI11's own conversion
// reads "-1" and anything past 2^64 - 1 as 18446744073709551615, "010" as octal
// and "true" as 1; these accept decimal digits only, within a stated range.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>
#include <string>

#include "cli/commands.hpp"
#include "rotavg/core/request/whole_number.hpp"

namespace rotavg::cli {

using request::kMaxSeed;
using request::whole_number_range;

// `text` as a decimal number in [min, max]; else UsageError "OPTION TEXT: REQUIREMENT"
// (by default whole_number_range).
inline std::uint64_t parse_whole_number(const std::string& text, const std::string& option,
                                        std::uint64_t min, std::uint64_t max,
                                        const std::string& requirement = "") {
  try {
    return request::parse_whole_number(text, option, min, max, requirement);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

// Adds option `names` ("-n,--count") bound to `target`, accepting [min, max] only. The
// check runs while parsing (a UsageError out of CLI::App::parse: exit code 2) and hands
// CLI11 the plain decimal, which it converts exactly.
template <typename T>
CLI::Option* add_whole_number_option(CLI::App& cmd, const std::string& names, T& target,
                                     std::uint64_t min, std::uint64_t max, const std::string& help,
                                     const std::string& requirement = "") {
  CLI::Option* opt = cmd.add_option(names, target, help);
  const std::string option = "--" + opt->get_lnames().front();
  opt->transform(CLI::Validator(
                     [option, min, max, requirement](std::string& text) {
                       text =
                           std::to_string(parse_whole_number(text, option, min, max, requirement));
                       return std::string();
                     },
                     ""),
                 "");
  return opt->type_name("N");
}

// `--seed`, the same for every command that draws random numbers.
inline CLI::Option* add_seed_option(CLI::App& cmd, std::uint64_t& seed, const std::string& help) {
  return add_whole_number_option(
             cmd, "--seed", seed, 0, kMaxSeed,
             help + " (a whole number from 0 to " + std::to_string(kMaxSeed) + ")")
      ->type_name("S")
      ->capture_default_str();
}

}  // namespace rotavg::cli
