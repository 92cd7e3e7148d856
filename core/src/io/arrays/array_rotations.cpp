#include "io/arrays/array_rotations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <system_error>
#include <thread>

#include "io/arrays/array_blocks.hpp"
#include "io/text/read_convert.hpp"
#include "io/text/read_layout.hpp"
#include "io/text/read_text.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/io/rotation_format.hpp"

namespace rotavg::io::detail {
namespace {

constexpr std::size_t kBlockSamples = 8192;
constexpr std::size_t kParallelSamples = 1 << 16;  // below this a second thread does not pay

// Converts samples [begin, end) of an array, checking each as the text reader
// checks a row. Keeps the first error (an InputError naming the sample) and
// the warnings.
class RangeConverter {
 public:
  RangeConverter(const ArrayInfo& a, const Addressing& ad, const Layout& layout,
                 const std::string& file, std::size_t begin, std::size_t end)
      : a_(a),
        ad_(ad),
        layout_(layout),
        file_(file),
        begin_(begin),
        end_(end),
        first_offset_(*std::min_element(ad.component_offset.begin(), ad.component_offset.end())) {}

  // `out` has room for every sample of the array.
  void run(Quat* out, Monitor* monitor) {
    try {
      convert(out, monitor);
    } catch (...) {
      error = std::current_exception();
    }
  }

  std::exception_ptr error;
  Warnings warnings;

 private:
  void convert(Quat* out, Monitor* monitor) {
    const std::size_t m = ad_.component_offset.size();
    BlockReader reader(a_, ad_, file_);
    std::vector<double> block;
    std::string message;
    for (std::size_t begin = begin_; begin < end_; begin += kBlockSamples) {
      const std::size_t end = std::min(end_, begin + kBlockSamples);
      reader.read(begin, end, block);
      for (std::size_t s = begin; s < end; ++s) {
        const double* c = &block[(s - begin) * m];
        for (std::size_t k = 0; k < m; ++k) {
          if (!std::isfinite(c[k])) {
            throw InputError(
                file_, 0, 0,
                where(s, static_cast<int>(k)) + "non-finite value " + number_text(c[k]));
          }
        }
        message.clear();
        int component = -1;
        const Verdict v =
            convert_row(layout_, c, out[s], message, warnings.wants_text(), component);
        if (v == Verdict::error) throw InputError(file_, 0, 0, where(s, component) + message);
        if (v == Verdict::warning) {
          if (warnings.wants_text()) {
            warnings.add(0, 0, where(s, component) + message);
          } else {
            warnings.count();
          }
        }
      }
      if (monitor != nullptr) monitor->advance((end - begin) * m * a_.item_size);
    }
  }

  // "array rotation 5 (element [5, :, :], byte offset 488): "
  std::string where(std::size_t s, int component) const {
    const std::size_t el =
        s * ad_.sample_stride +
        (component < 0 ? first_offset_ : ad_.component_offset[static_cast<std::size_t>(component)]);
    return a_.name + " rotation " + std::to_string(s) + " (element " +
           index_text(ad_, s, component) +
           (a_.byte_offsets ? ", byte offset " + std::to_string(a_.offset + el * a_.item_size)
                            : std::string()) +
           "): ";
  }

  const ArrayInfo& a_;
  const Addressing& ad_;
  const Layout& layout_;
  const std::string& file_;
  std::size_t begin_, end_;
  std::size_t first_offset_;
};

Layout conversion_layout(const RotationFormat& format, const ReadOptions& options,
                         Warnings& warnings) {
  Layout layout;
  layout.format = format;
  if (options.degrees) {
    if (has_angles(format.kind)) {
      layout.angle_scale = kPi / 180.0;
    } else {
      warnings.add(0, 0, "--degrees has no effect on " + format.name);
    }
  }
  layout.orthonormalize = options.orthonormalize;
  if (options.orthonormalize && format.kind != RotationKind::matrix) {
    warnings.add(0, 0, "--orthonormalize has no effect on " + format.name);
  }
  return layout;
}

// A vector of `samples` numbers, in any order.
std::vector<double> read_vector(const ArrayInfo& a, std::size_t samples, const std::string& file,
                                const char* what) {
  const std::vector<std::size_t>& s = a.shape;
  const bool vector =
      (s.size() == 1 && s[0] == samples) ||
      (s.size() == 2 && ((s[0] == samples && s[1] == 1) || (s[0] == 1 && s[1] == samples)));
  if (!vector) {
    throw InputError(file, 0, 0,
                     std::string(what) + " " + a.name + " has shape " + shape_text(s) +
                         ": it needs one value per rotation (" + std::to_string(samples) + ")");
  }
  ArrayInfo flat = a;
  flat.shape = {samples};
  const Addressing ad = vector_addressing(flat);
  BlockReader reader(flat, ad, file);
  std::vector<double> values;
  reader.read(0, samples, values);
  return values;
}

}  // namespace

ReadResult read_array_rotations(const ArrayInfo& array, const std::string& file,
                                const std::string& container, const ReadOptions& options,
                                Warnings& warnings, Monitor* monitor) {
  const Interpretation it = interpret_shape(array, file, options, warnings);
  const Layout layout = conversion_layout(it.format, options, warnings);
  const std::size_t n = it.addressing.samples;
  if (monitor != nullptr) monitor->set_total(element_count(array.shape) * array.item_size);
  ReadResult result;
  result.set.rotations.resize(n);
  // Two halves on two threads for large arrays, each with its own warnings;
  // the first error in sample order wins.
  std::vector<RangeConverter> parts;
  const bool two = n >= kParallelSamples && std::thread::hardware_concurrency() >= 2;
  const std::size_t half = two ? n / 2 : n;
  parts.emplace_back(array, it.addressing, layout, file, 0, half);
  if (two) parts.emplace_back(array, it.addressing, layout, file, half, n);
  Quat* out = result.set.rotations.data();
  std::thread other;
  if (two) {
    try {
      other = std::thread([&] { parts[1].run(out, monitor); });
    } catch (const std::system_error&) {
      // No thread to be had: the second half after the first, on this one.
    }
  }
  parts[0].run(out, monitor);
  if (other.joinable()) {
    other.join();
  } else if (two) {
    parts[1].run(out, monitor);
  }
  for (RangeConverter& p : parts) {
    if (p.error) std::rethrow_exception(p.error);
    warnings.append(p.warnings);
  }
  result.format = container + " " + it.format.name;
  return result;
}

std::vector<double> read_array_weights(const ArrayInfo& array, std::size_t samples,
                                       const std::string& file) {
  std::vector<double> w = read_vector(array, samples, file, "weights");
  bool some = false;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (!std::isfinite(w[i]) || w[i] < 0.0) {
      throw InputError(file, 0, 0,
                       "weights " + array.name + " element " + std::to_string(i) + ": " +
                           (std::isfinite(w[i]) ? "negative weight " : "non-finite weight ") +
                           number_text(w[i]));
    }
    some = some || w[i] > 0.0;
  }
  if (!some) {
    throw InputError(file, 0, 0, "every weight in " + array.name + " is zero: nothing to average");
  }
  return w;
}

std::vector<double> read_array_times(const ArrayInfo& array, std::size_t samples,
                                     const std::string& file) {
  std::vector<double> t = read_vector(array, samples, file, "times");
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]))
      throw InputError(file, 0, 0,
                       "times " + array.name + " element " + std::to_string(i) +
                           ": not a finite time " + number_text(t[i]));
  }
  return t;
}

std::vector<std::string> read_array_labels(const ArrayInfo& array, std::size_t samples,
                                           const std::string& file) {
  const std::vector<double> v = read_vector(array, samples, file, "labels");
  std::vector<std::string> labels;
  labels.reserve(v.size());
  for (double x : v) labels.push_back(number_text(x));
  return labels;
}

}  // namespace rotavg::io::detail
