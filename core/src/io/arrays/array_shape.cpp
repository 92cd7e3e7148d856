#include "io/arrays/array_shape.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <optional>

#include "rotavg/core/text.hpp"

namespace rotavg::io::detail {
namespace {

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

class ShapeReader {
 public:
  ShapeReader(const ArrayInfo& a, const std::string& file, const ReadOptions& options,
              Warnings& warnings)
      : a_(a), file_(file), options_(options), warnings_(warnings) {}

  Interpretation interpret() {
    const std::string low = lower_ascii(options_.format);
    if (!low.empty() && low != "auto") {
      given_ = parse_rotation_format(options_.format);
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
    if (given_ && given_->kind != RotationKind::matrix) {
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
    return {canonical_format(RotationKind::matrix), address(a_, sample_first, std::move(other))};
  }

  Interpretation rows() {
    const std::vector<std::size_t>& s = a_.shape;
    const std::size_t k = s[1];
    RotationFormat format;
    if (given_) {
      format = *given_;
      if (static_cast<std::size_t>(component_count(format.kind)) != k) {
        throw error(format.name + " needs " + std::to_string(component_count(format.kind)) +
                    " columns, " + a_.name + " is " + shape_text(s) + transposed_hint());
      }
    } else if (k == 9) {
      format = canonical_format(RotationKind::matrix);
    } else if (k == 3) {
      format = canonical_format(RotationKind::rotvec);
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
  std::optional<RotationFormat> given_;
};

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

Addressing vector_addressing(const ArrayInfo& a) { return address(a, true, {{}}); }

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

Interpretation interpret_shape(const ArrayInfo& a, const std::string& file,
                               const ReadOptions& options, Warnings& warnings) {
  return ShapeReader(a, file, options, warnings).interpret();
}

}  // namespace rotavg::io::detail
