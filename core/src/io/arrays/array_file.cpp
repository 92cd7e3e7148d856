#include "io/arrays/array_file.hpp"

#include <cctype>

#include "rotavg/core/text.hpp"

namespace rotavg::io::detail {
ReadResult read_array_file(const ArrayFile& arrays, const std::string& file,
                           const std::string& container, const std::string& kind,
                           const ReadOptions& options, Monitor* monitor) {
  const std::vector<ArrayEntry>& entries = arrays.entries();
  const ArrayChoice choice = choose_arrays(entries, options, file, kind);
  Warnings warnings;
  const OpenedArray rotations = arrays.open(choice.rotations);
  ReadResult result =
      read_array_rotations(rotations.info, file, container, options, warnings, monitor);
  result.format += " (" + kind + " " + entries[choice.rotations].name + ")";
  const std::size_t n = result.set.size();
  if (choice.weights) {
    const OpenedArray w = arrays.open(*choice.weights);
    result.set.weights = read_array_weights(w.info, n, file);
    result.weights_column = entries[*choice.weights].name;
  }
  if (choice.labels) {
    const ArrayEntry& e = entries[*choice.labels];
    const bool fits = element_count(e.shape) == n && e.shape.size() <= 2;
    if (fits || !choice.default_labels) {
      const OpenedArray l = arrays.open(*choice.labels);
      result.set.labels = read_array_labels(l.info, n, file);
    } else {
      warnings.add(0, 0,
                   kind + " '" + e.name + "' (" + shape_text(e.shape) + ") is not one value per " +
                       "rotation: not used as labels");
    }
  }
  if (choice.times) {
    const ArrayEntry& e = entries[*choice.times];
    if ((element_count(e.shape) == n && e.shape.size() <= 2) || !choice.default_times) {
      result.set.times = read_array_times(arrays.open(*choice.times).info, n, file);
      result.time_column = e.name;
      result.time_unit = lower_ascii(e.name) == "frame" ? "frame" : "s";
    } else if (choice.times != choice.labels) {  // else said once, for the labels
      warnings.add(0, 0,
                   kind + " '" + e.name + "' (" + shape_text(e.shape) + ") is not one value per " +
                       "rotation: not used as times");
    }
  }
  result.warnings = warnings.format(file);
  return result;
}

}  // namespace rotavg::io::detail
