#include "array_rotations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

#include "read_convert.hpp"
#include "read_format.hpp"
#include "read_layout.hpp"
#include "read_text.hpp"
#include "rotavg/core/angles.hpp"

namespace rotavg::io::detail {
namespace {

constexpr std::size_t kBlockSamples = 8192;

// Where sample s's component c (canonical order) is, in elements from element 0:
// s * sample_stride + component_offset[c].
struct Addressing {
  std::size_t samples = 0;
  bool sample_axis_first = true;
  std::size_t sample_stride = 1;
  std::vector<std::size_t> component_offset;
  std::vector<std::vector<std::size_t>> component_index;  // the other axes' indices
};

std::vector<std::size_t> strides(const ArrayInfo& a) {
  std::vector<std::size_t> st(a.shape.size(), 1);
  if (a.fortran_order) {
    for (std::size_t d = 1; d < a.shape.size(); ++d) st[d] = st[d - 1] * a.shape[d - 1];
  } else {
    for (std::size_t d = a.shape.size() - 1; d-- > 0;) st[d] = st[d + 1] * a.shape[d + 1];
  }
  return st;
}

// `other[c]`: the indices of the non-sample axes of canonical component c.
Addressing address(const ArrayInfo& a, bool first, std::vector<std::vector<std::size_t>> other) {
  const std::vector<std::size_t> st = strides(a);
  Addressing ad;
  ad.sample_axis_first = first;
  const std::size_t axis = first ? 0 : a.shape.size() - 1;
  ad.samples = a.shape[axis];
  ad.sample_stride = st[axis];
  for (const std::vector<std::size_t>& idx : other) {
    std::size_t off = 0;
    for (std::size_t k = 0, d = 0; d < a.shape.size(); ++d) {
      if (d != axis) off += idx[k++] * st[d];
    }
    ad.component_offset.push_back(off);
  }
  ad.component_index = std::move(other);
  return ad;
}

double element(const unsigned char* p, const ArrayInfo& a) {
  if (a.item_size == 8) {
    std::uint64_t u = 0;
    std::memcpy(&u, p, 8);
    if (a.swap_bytes) u = __builtin_bswap64(u);
    double v = 0.0;
    std::memcpy(&v, &u, 8);
    return v;
  }
  std::uint32_t u = 0;
  std::memcpy(&u, p, 4);
  if (a.swap_bytes) u = __builtin_bswap32(u);
  float v = 0.0f;
  std::memcpy(&v, &u, 4);
  return static_cast<double>(v);
}

// "[5, 1, 2]"; the whole rotation (component < 0) is "[5, :, :]".
std::string index_text(const Addressing& ad, std::size_t sample, int component) {
  std::vector<std::string> idx(ad.component_index[0].size(), ":");
  if (component >= 0) {
    const std::vector<std::size_t>& c = ad.component_index[static_cast<std::size_t>(component)];
    for (std::size_t k = 0; k < c.size(); ++k) idx[k] = std::to_string(c[k]);
  }
  idx.insert(ad.sample_axis_first ? idx.begin() : idx.end(), std::to_string(sample));
  std::string s = "[";
  for (std::size_t k = 0; k < idx.size(); ++k) s += (k ? ", " : "") + idx[k];
  return s + "]";
}

// Reads the components of samples [begin, end) into `out` (canonical order,
// `m` per sample). Throws when the input has fewer bytes than the shape says.
class BlockReader {
 public:
  BlockReader(const ArrayInfo& a, const Addressing& ad, const std::string& file)
      : a_(a), ad_(ad), file_(file), m_(ad.component_offset.size()) {}

  void read(std::size_t begin, std::size_t end, std::vector<double>& out) {
    const std::size_t n = end - begin;
    out.resize(n * m_);
    if (ad_.sample_stride == 1 && m_ > 1) {  // one run of samples per component
      for (std::size_t c = 0; c < m_; ++c) {
        const unsigned char* p = bytes(ad_.component_offset[c] + begin, n);
        for (std::size_t s = 0; s < n; ++s) out[s * m_ + c] = element(p + s * a_.item_size, a_);
      }
      return;
    }
    // The samples one after the other: one run for the block.
    const std::size_t span =
        (n - 1) * ad_.sample_stride +
        *std::max_element(ad_.component_offset.begin(), ad_.component_offset.end()) + 1;
    const unsigned char* p = bytes(begin * ad_.sample_stride, span);
    for (std::size_t s = 0; s < n; ++s) {
      for (std::size_t c = 0; c < m_; ++c) {
        out[s * m_ + c] =
            element(p + (s * ad_.sample_stride + ad_.component_offset[c]) * a_.item_size, a_);
      }
    }
  }

 private:
  const unsigned char* bytes(std::size_t first_element, std::size_t count) {
    const std::size_t at = a_.offset + first_element * a_.item_size;
    const std::size_t want = count * a_.item_size;
    const std::string_view got = a_.bytes->peek(at, want, scratch_);
    if (got.size() < want) {
      throw InputError(file_, 0, 0,
                       "truncated: " + a_.name + " " + shape_text(a_.shape) +
                           " needs data up to byte offset " + std::to_string(at + want) +
                           ", the file ends at " + std::to_string(at + got.size()));
    }
    return reinterpret_cast<const unsigned char*>(got.data());
  }

  const ArrayInfo& a_;
  const Addressing& ad_;
  const std::string& file_;
  std::size_t m_;
  std::string scratch_;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

struct Interpretation {
  Format format;
  Addressing addressing;
};

class ShapeReader {
 public:
  ShapeReader(const ArrayInfo& a, const std::string& file, const ReadOptions& options,
              Warnings& warnings)
      : a_(a), file_(file), options_(options), warnings_(warnings) {}

  Interpretation interpret() {
    const std::string low = lower(options_.format);
    if (!low.empty() && low != "auto") {
      given_ = parse_format(options_.format);
      if (!given_) throw error("unknown format '" + options_.format + "'");
    }
    const std::vector<std::size_t>& s = a_.shape;
    if (std::find(s.begin(), s.end(), 0) != s.end()) {
      throw error(a_.name + " " + shape_text(s) + " is empty (no rotations)");
    }
    const std::size_t elements = element_count(s);
    const std::size_t size = a_.bytes->size();
    const bool addressable = elements != 0 && elements <= SIZE_MAX / a_.item_size;
    if (!addressable || a_.offset > size || elements * a_.item_size > size - a_.offset) {
      throw error("truncated: " + a_.name + " " + shape_text(s) + " needs " +
                  (!addressable ? std::string("more bytes than can be addressed")
                                : std::to_string(elements * a_.item_size) + " bytes of data") +
                  " from byte offset " + std::to_string(a_.offset) + ", the file has " +
                  std::to_string(size > a_.offset ? size - a_.offset : 0));
    }
    if (s.size() == 3) return matrices();
    if (s.size() == 2) return rows();
    throw error(a_.name + " has shape " + shape_text(s) + ": " + kShapes);
  }

 private:
  static constexpr const char* kShapes =
      "rotations are 3x3xN or Nx3x3 (matrices), Nx4 (quaternions or axis-angle), Nx3 (rotation "
      "vectors or Euler angles) or Nx9 (matrices row-major)";

  InputError error(const std::string& message) const { return InputError(file_, 0, 0, message); }

  Interpretation matrices() {
    const std::vector<std::size_t>& s = a_.shape;
    const bool last = s[0] == 3 && s[1] == 3, first = s[1] == 3 && s[2] == 3;
    if (!last && !first) throw error(a_.name + " has shape " + shape_text(s) + ": " + kShapes);
    if (given_ && given_->kind != Kind::matrix) {
      throw error("--format " + given_->name + " does not fit " + a_.name + " " + shape_text(s) +
                  " (matrices)");
    }
    bool sample_first = first;
    if (first && last) {
      sample_first = !a_.matlab;
      warnings_.add(0, 0,
                    a_.name + " 3x3x3: read as " +
                        (sample_first ? "Nx3x3 (NumPy's" : "3x3xN (MATLAB's") +
                        " stacking of matrices)");
    }
    std::vector<std::vector<std::size_t>> other;
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) other.push_back({i, j});  // R(i, j): r11..r33
    }
    return {*parse_format("matrix"), address(a_, sample_first, std::move(other))};
  }

  Interpretation rows() {
    const std::vector<std::size_t>& s = a_.shape;
    const std::size_t k = s[1];
    Format format;
    if (given_) {
      format = *given_;
      if (static_cast<std::size_t>(component_count(format.kind)) != k) {
        throw error(format.name + " needs " + std::to_string(component_count(format.kind)) +
                    " columns, " + a_.name + " is " + shape_text(s) + transposed_hint());
      }
    } else if (k == 9) {
      format = *parse_format("matrix");
    } else if (k == 3) {
      format = *parse_format("rotvec");
      if (s[0] == 3) {
        warnings_.add(0, 0,
                      a_.name + " 3x3: read as 3 rotation vectors (rows); one matrix is 1x3x3");
      }
    } else if (k == 4) {
      throw FormatNeeded(
          file_, 0, 0,
          a_.name + " " + shape_text(s) + ": quat-wxyz, quat-xyzw or axis-angle? Give --format");
    } else {
      throw error(a_.name + " has shape " + shape_text(s) + ": " + kShapes + transposed_hint());
    }
    std::vector<std::vector<std::size_t>> other(k);
    for (std::size_t col = 0; col < k; ++col) {
      other[static_cast<std::size_t>(format.positional[col])] = {col};
    }
    return {format, address(a_, true, std::move(other))};
  }

  std::string transposed_hint() const {
    const std::size_t r = a_.shape[0];
    if (r == 3 || r == 4 || r == 9) {
      return " (rotations are rows: is it transposed? Store its transpose, Nx" + std::to_string(r) +
             ")";
    }
    return "";
  }

  const ArrayInfo& a_;
  const std::string& file_;
  const ReadOptions& options_;
  Warnings& warnings_;
  std::optional<Format> given_;
};

Layout conversion_layout(const Format& format, const ReadOptions& options, Warnings& warnings) {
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
  if (options.orthonormalize && format.kind != Kind::matrix) {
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
  const Addressing ad = address(flat, true, {{}});
  BlockReader reader(flat, ad, file);
  std::vector<double> values;
  reader.read(0, samples, values);
  return values;
}

}  // namespace

std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string s;
  for (std::size_t d : shape) s += (s.empty() ? "" : "x") + std::to_string(d);
  return shape.empty() ? "() (a scalar)" : s;
}

std::size_t element_count(const std::vector<std::size_t>& shape) {
  std::size_t n = 1;
  for (std::size_t d : shape) {
    if (d != 0 && n > SIZE_MAX / d) return 0;
    n *= d;
  }
  return n;
}

bool rotation_shape(const std::vector<std::size_t>& s) {
  if (element_count(s) == 0) return false;
  if (s.size() == 3) return (s[0] == 3 && s[1] == 3) || (s[1] == 3 && s[2] == 3);
  return s.size() == 2 && (s[1] == 3 || s[1] == 4 || s[1] == 9);
}

ReadResult read_array_rotations(const ArrayInfo& array, const std::string& file,
                                const std::string& container, const ReadOptions& options,
                                Warnings& warnings, Monitor* monitor) {
  const Interpretation it = ShapeReader(array, file, options, warnings).interpret();
  const Layout layout = conversion_layout(it.format, options, warnings);
  const Addressing& ad = it.addressing;
  const std::size_t m = ad.component_offset.size();
  const std::size_t first_offset =
      *std::min_element(ad.component_offset.begin(), ad.component_offset.end());
  if (monitor != nullptr) monitor->set_total(element_count(array.shape) * array.item_size);

  ReadResult result;
  result.set.rotations.resize(ad.samples);
  BlockReader reader(array, ad, file);
  std::vector<double> block;
  std::string message;
  for (std::size_t begin = 0; begin < ad.samples; begin += kBlockSamples) {
    const std::size_t end = std::min(ad.samples, begin + kBlockSamples);
    reader.read(begin, end, block);
    for (std::size_t s = begin; s < end; ++s) {
      const double* c = &block[(s - begin) * m];
      int bad = -1;
      for (std::size_t k = 0; k < m && bad < 0; ++k) {
        if (!std::isfinite(c[k])) bad = static_cast<int>(k);
      }
      const auto where = [&](int component) {
        const std::size_t el =
            s * ad.sample_stride + (component < 0
                                        ? first_offset
                                        : ad.component_offset[static_cast<std::size_t>(component)]);
        return array.name + " rotation " + std::to_string(s) + " (element " +
               index_text(ad, s, component) +
               (array.byte_offsets
                    ? ", byte offset " + std::to_string(array.offset + el * array.item_size)
                    : std::string()) +
               "): ";
      };
      if (bad >= 0) {
        throw InputError(file, 0, 0, where(bad) + "non-finite value " + number_text(c[bad]));
      }
      message.clear();
      int component = -1;
      const Verdict v = convert_row(layout, c, result.set.rotations[s], message,
                                    warnings.wants_text(), component);
      if (v == Verdict::error) throw InputError(file, 0, 0, where(component) + message);
      if (v == Verdict::warning) {
        if (warnings.wants_text()) {
          warnings.add(0, 0, where(component) + message);
        } else {
          warnings.count();
        }
      }
    }
    if (monitor != nullptr) monitor->advance((end - begin) * m * array.item_size);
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

std::vector<std::string> read_array_labels(const ArrayInfo& array, std::size_t samples,
                                           const std::string& file) {
  const std::vector<double> v = read_vector(array, samples, file, "labels");
  std::vector<std::string> labels;
  labels.reserve(v.size());
  for (double x : v) labels.push_back(number_text(x));
  return labels;
}

}  // namespace rotavg::io::detail
