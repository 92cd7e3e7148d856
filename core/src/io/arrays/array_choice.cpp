#include "io/arrays/array_choice.hpp"

#include <cctype>

#include "io/arrays/array_rotations.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::io::detail {
namespace {

std::string describe(const ArrayEntry& e) {
  return "'" + e.name + "' (" + (e.refusal.empty() ? shape_text(e.shape) : e.refusal) + ")";
}

// The entry named `spec` (exact name first, then ignoring case), or nullopt.
std::optional<std::size_t> find(const std::vector<ArrayEntry>& entries, const std::string& spec) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].name == spec) return i;
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string name = lower_ascii(entries[i].name);
    if (name == lower_ascii(spec) || name + ".npy" == lower_ascii(spec)) return i;
  }
  return std::nullopt;
}

std::string plural(const std::string& kind) { return kind == "entry" ? "entries" : kind + "s"; }

std::size_t named(const std::vector<ArrayEntry>& entries, const std::string& spec,
                  const std::string& option, const std::string& file, const std::string& kind) {
  const std::optional<std::size_t> i = find(entries, spec);
  if (!i) {
    throw InputError(file, 0, 0,
                     option + " " + spec + ": no such " + kind + " (" + plural(kind) + ": " +
                         list_arrays(entries) + ")");
  }
  if (!entries[*i].refusal.empty()) {
    throw InputError(file, 0, 0,
                     option + " " + spec + ": " + kind + " '" + entries[*i].name + "' is " +
                         entries[*i].refusal + "; rotavg reads real double or single arrays");
  }
  return *i;
}

// The first array called one of `names` (not `except`). One that cannot be
// read is an error when `required` (weights are not dropped silently), else skipped.
std::optional<std::size_t> by_default_name(const std::vector<ArrayEntry>& entries,
                                           std::initializer_list<const char*> names,
                                           std::size_t except, bool required,
                                           const std::string& file, const std::string& kind) {
  for (const char* n : names) {
    const std::optional<std::size_t> i = find(entries, n);
    if (!i || *i == except) continue;
    if (entries[*i].refusal.empty()) return i;
    if (required) {
      throw InputError(file, 0, 0,
                       kind + " '" + entries[*i].name + "' is " + entries[*i].refusal +
                           ": its weights cannot be read (--weights none ignores it)");
    }
  }
  return std::nullopt;
}

// "'R' (3x3x100: matrices)": a candidate for the rotations, for messages.
std::string describe_candidate(const ArrayEntry& e) {
  return "'" + e.name + "' (" + shape_text(e.shape) + ": " + array_reads_as(e.shape) + ")";
}

}  // namespace

std::string list_arrays(const std::vector<ArrayEntry>& entries) {
  std::string s;
  for (const ArrayEntry& e : entries) s += (s.empty() ? "" : ", ") + describe(e);
  return s.empty() ? "none" : s;
}

ArrayChoice choose_arrays(const std::vector<ArrayEntry>& entries, const ReadOptions& options,
                          const std::string& file, const std::string& kind) {
  ArrayChoice choice;
  if (!options.variable.empty()) {
    choice.rotations = named(entries, options.variable, "--variable", file, kind);
  } else {
    std::vector<std::size_t> fit;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      if (entries[i].refusal.empty() && rotation_shape(entries[i].shape)) fit.push_back(i);
    }
    if (fit.size() != 1) {
      if (fit.empty()) {
        throw InputError(file, 0, 0,
                         "no " + kind + " holds rotations (3x3xN, Nx3x3, Nx4, Nx3 or Nx9 real " +
                             "double or single); " + plural(kind) + ": " + list_arrays(entries));
      }
      std::string which;
      for (std::size_t i : fit)
        which += (which.empty() ? "" : ", ") + describe_candidate(entries[i]);
      throw VariableNeeded(file, 0, 0,
                           "several " + plural(kind) + " could hold the rotations: " + which +
                               "; choose one with --variable NAME");
    }
    choice.rotations = fit[0];
  }
  const std::string& w = options.weights_column;
  if (lower_ascii(w) != "none") {
    choice.weights = w.empty() ? by_default_name(entries, {"weight", "weights"}, choice.rotations,
                                                 true, file, kind)
                               : named(entries, w, "--weights", file, kind);
  }
  const std::string& l = options.label_column;
  if (l.empty()) {
    choice.labels =
        by_default_name(entries, {"label", "time"}, choice.rotations, false, file, kind);
    choice.default_labels = true;
  } else {
    choice.labels = named(entries, l, "--label", file, kind);
  }
  const std::string& t = options.time_column;
  if (lower_ascii(t) != "none") {
    choice.times = t.empty() ? by_default_name(entries, {"time", "t", "frame"}, choice.rotations,
                                               false, file, kind)
                             : named(entries, t, "--time-column", file, kind);
    choice.default_times = t.empty();
  }
  if (choice.times && (*choice.times == choice.rotations || choice.times == choice.weights)) {
    if (!choice.default_times)
      throw InputError(file, 0, 0,
                       "--time-column names the " + kind + " of the rotations or weights");
    choice.times.reset();
  }
  if (choice.weights && (*choice.weights == choice.rotations)) {
    throw InputError(file, 0, 0, "the weights and the rotations are the same " + kind);
  }
  if (choice.labels && (*choice.labels == choice.rotations || choice.labels == choice.weights)) {
    if (choice.default_labels) {
      choice.labels.reset();
    } else {
      throw InputError(file, 0, 0, "--label names the " + kind + " of the rotations or weights");
    }
  }
  return choice;
}

}  // namespace rotavg::io::detail

namespace rotavg::io {

std::string array_reads_as(const std::vector<std::size_t>& s) {
  if (detail::rotation_shape(s)) {
    if (s.size() == 3) return "matrices";
    if (s[1] == 9) return "matrices (row-major)";
    if (s[1] == 4) return "quaternions or axis-angle";
    return "rotation vectors or Euler angles";
  }
  const std::size_t n = detail::element_count(s);
  const bool vector = s.size() == 1 || (s.size() == 2 && (s[0] == 1 || s[1] == 1));
  return n > 0 && vector ? "vector" : "";
}

}  // namespace rotavg::io
