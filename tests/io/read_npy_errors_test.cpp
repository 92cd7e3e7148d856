// Bad NumPy files: each problem an InputError naming the file and the byte
// offset or the element, never a crash or a silent guess.
#include "io_test_util.hpp"
#include "npy_writer.hpp"

namespace {

using iotest::NpyStyle;
using rotavg::io::ReadOptions;

std::string identity_rows(std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i)
    s += iotest::npy_data({1, 9}, {1, 0, 0, 0, 1, 0, 0, 0, 1}, {});
  return s;
}

// The message of the InputError reading `bytes` as "a.npy" (empty if none).
std::string message_of(const std::string& bytes, const ReadOptions& o = {}) {
  try {
    rotavg::io::parse_rotations(bytes, "a.npy", o);
  } catch (const rotavg::io::InputError& e) {
    EXPECT_EQ(e.file, "a.npy");
    EXPECT_EQ(std::string(e.what()), "a.npy: " + e.message);
    return e.message;
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

std::string header(const std::string& dict, int version = 1) {
  return iotest::npy_header(dict, version);
}

const std::string kDict = "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 9), }";

TEST(ReadNpyErrors, MagicVersionAndLength) {
  EXPECT_EQ(message_of(std::string("\x93NUMPY\x04\x00", 8) + "xxxxxxxxxxxx"),
            "byte offset 6: .npy format version 4.0 (known: 1.0, 2.0, 3.0)");
  EXPECT_EQ(message_of(std::string("\x93NUMPY\x01\x00", 8)),
            "byte offset 8: truncated .npy header");
  std::string h = header(kDict);
  EXPECT_EQ(message_of(h.substr(0, 40)),
            "byte offset 40: truncated: the header says it is 118 bytes long, the file ends first");
  EXPECT_EQ(message_of(std::string("\x93NUMPY\x02\x00\xff\xff\xff\x7f", 12) + "{}"),
            "byte offset 8: header length 2147483647 is not believable");
}

TEST(ReadNpyErrors, TheHeaderDict) {
  const auto bad = [](const std::string& dict) {
    return message_of(header(dict) + identity_rows(2));
  };
  EXPECT_EQ(bad("{'descr': '<f8', 'fortran_order': False, }"),
            "byte offset 51: the header lacks 'shape'");
  EXPECT_EQ(bad("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 9), 'x': 1}"),
            "byte offset 68: unknown key 'x' in the header");
  EXPECT_EQ(bad("{'descr': '<f8', 'fortran_order': maybe, 'shape': (2, 9)}"),
            "byte offset 44: 'fortran_order' is neither True nor False");
  EXPECT_EQ(bad("{'descr': '<f8', 'fortran_order': False, 'shape': (2, -9)}"),
            "byte offset 64: a dimension of 'shape' is not a non-negative integer");
  EXPECT_EQ(bad("{'descr': '<f8', 'fortran_order': False, 'shape': [2, 9]}"),
            "byte offset 60: 'shape' is not a tuple");
  EXPECT_EQ(bad("{'descr': '<f8' 'fortran_order': False}"),
            "byte offset 26: expected ',' or '}' in the header");
  EXPECT_EQ(bad("{'descr': '<f8, 'fortran_order': False, 'shape': (2, 9)}"),
            "byte offset 27: expected ',' or '}' in the header");  // the string ended at '
  EXPECT_EQ(bad("{'descr' '<f8', 'fortran_order': False, 'shape': (2, 9)}"),
            "byte offset 19: expected ':' in the header");
}

TEST(ReadNpyErrors, DtypesOtherThanFloat64AndFloat32) {
  for (const char* d : {"<i8", "<c16", "|u1", "<f2", "|b1", "f8", "<U3"}) {
    SCOPED_TRACE(d);
    const std::string dict =
        std::string("{'descr': '") + d + "', 'fortran_order': False, 'shape': (2, 9), }";
    EXPECT_EQ(message_of(header(dict) + identity_rows(2)),
              std::string("byte offset 20: dtype '") + d +
                  "': rotavg reads float64 or float32 ('<f8', '>f8', '<f4', '>f4')");
  }
  EXPECT_EQ(
      message_of(header("{'descr': [('x', '<f8')], 'fortran_order': False, 'shape': (2,), }") +
                 identity_rows(2)),
      "byte offset 20: 'descr' is not a simple dtype string (a structured dtype?): rotavg "
      "reads float64 or float32");
}

TEST(ReadNpyErrors, TheDataDoesNotMatchTheHeader) {
  const std::string h = header(kDict);  // 128 bytes
  EXPECT_EQ(message_of(h + identity_rows(2).substr(0, 100)),
            "truncated: array 2x9 needs 144 bytes of data from byte offset 128, the file has 100");
  EXPECT_EQ(message_of(h + identity_rows(3)),
            "byte offset 272: 72 bytes after the data of shape 2x9 (<f8): the header does not "
            "describe the file");
  const std::string huge =
      header("{'descr': '<f8', 'fortran_order': False, 'shape': (1000000000000000000, 3, 3), }");
  EXPECT_EQ(message_of(huge + identity_rows(1)),
            "truncated: array 1000000000000000000x3x3 needs more bytes than can be addressed from "
            "byte offset 128, the file has 72");
}

TEST(ReadNpyErrors, ShapesThatHoldNoRotations) {
  const std::string rule =
      ": rotations are 3x3xN or Nx3x3 (matrices), Nx4 (quaternions or axis-angle), Nx3 "
      "(rotation vectors or Euler angles) or Nx9 (matrices row-major)";
  EXPECT_EQ(message_of(iotest::npy_bytes({4}, {1, 0, 0, 0})), "array has shape 4" + rule);
  EXPECT_EQ(message_of(iotest::npy_bytes({2, 5}, std::vector<double>(10, 0.0))),
            "array has shape 2x5" + rule);
  EXPECT_EQ(message_of(iotest::npy_bytes({4, 6}, std::vector<double>(24, 0.0))),
            "array has shape 4x6" + rule +
                " (rotations are rows: is it transposed? Store its transpose, Nx4)");
  EXPECT_EQ(message_of(iotest::npy_bytes({2, 3, 3, 1}, std::vector<double>(18, 0.0))),
            "array has shape 2x3x3x1" + rule);
  EXPECT_EQ(message_of(iotest::npy_bytes({3, 2, 3}, std::vector<double>(18, 0.0))),
            "array has shape 3x2x3" + rule);
  EXPECT_EQ(message_of(iotest::npy_bytes({0, 3, 3}, {})), "array 0x3x3 is empty (no rotations)");
  EXPECT_EQ(message_of(iotest::npy_bytes({}, {1.0})), "array has shape () (a scalar)" + rule);
  ReadOptions o;
  o.format = "quat-wxyz";
  EXPECT_EQ(message_of(iotest::npy_bytes({2, 3}, std::vector<double>(6, 0.0)), o),
            "quat-wxyz needs 4 columns, array is 2x3");
  EXPECT_EQ(message_of(iotest::npy_bytes({2, 3, 3}, std::vector<double>(18, 0.0)), o),
            "--format quat-wxyz does not fit array 2x3x3 (matrices)");
}

TEST(ReadNpyErrors, ValuesBreakTheSameRulesAsInText) {
  std::vector<double> m{1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  m[9 + 5] = std::nan("");
  EXPECT_EQ(message_of(iotest::npy_bytes({2, 3, 3}, m)),
            "array rotation 1 (element [1, 1, 2], byte offset 240): non-finite value nan");
  NpyStyle fortran;
  fortran.fortran = true;  // element [1, 1, 2] is the 1 + 2*3 + 2*3*3... = 1 + 2*1 + 6*2 = 15th
  EXPECT_EQ(message_of(iotest::npy_bytes({2, 3, 3}, m, fortran)),
            "array rotation 1 (element [1, 1, 2], byte offset 248): non-finite value nan");
  m[9 + 5] = 0.01;
  EXPECT_EQ(message_of(iotest::npy_bytes({2, 3, 3}, m)),
            "array rotation 1 (element [1, :, :], byte offset 200): matrix is not orthonormal "
            "(max |R^T R - I| = 0.01, tolerance 1e-6); --orthonormalize projects it onto the "
            "nearest rotation");
  ReadOptions o;
  o.orthonormalize = true;
  const rotavg::io::ReadResult r =
      rotavg::io::parse_rotations(iotest::npy_bytes({2, 3, 3}, m), "a.npy", o);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].rfind("a.npy: array rotation 1 (element [1, :, :], byte offset 200): "
                                "matrix is not orthonormal",
                                0),
            0u)
      << r.warnings[0];
  m[9 + 5] = 0;
  m[9 + 8] = -1;
  EXPECT_NE(message_of(iotest::npy_bytes({2, 3, 3}, m)).find("improper (a reflection)"),
            std::string::npos);
  o.format = "quat-xyzw";
  EXPECT_EQ(message_of(iotest::npy_bytes({2, 4}, {0, 0, 0, 1, 0, 0, 0, 1.1}), o),
            "array rotation 1 (element [1, :], byte offset 160): quaternion norm 1.1 is not 1 "
            "(tolerance 1e-6): not a rotation");
}

TEST(ReadNpyErrors, OptionsANpyCannotHonour) {
  const std::string bytes = iotest::npy_bytes({1, 9}, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  ReadOptions o;
  o.weights_column = "w";
  EXPECT_EQ(message_of(bytes, o),
            "--weights w: a .npy file holds one array, the rotations (weights and labels come "
            "with an .npz or a MAT-file)");
  o = {};
  o.variable = "R";
  EXPECT_NE(message_of(bytes, o).find("--variable R: a .npy file holds one array"),
            std::string::npos);
  o = {};
  o.weights_column = "none";
  EXPECT_EQ(rotavg::io::parse_rotations(bytes, "a.npy", o).set.size(), 1u);
  o.variable = "R";
  EXPECT_EQ(message_of("1,0,0,0,1,0,0,0,1\n", o),
            "--variable R: a text file has no variables (it names an array of a .mat or .npz)");
}

TEST(ReadNpzErrors, BrokenArchives) {
  const std::string entry = iotest::npy_bytes({1, 9}, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  const std::string zip = iotest::zip_bytes({{"R.npy", entry}});
  EXPECT_EQ(message_of(zip.substr(0, zip.size() - 30)),
            "byte offset " + std::to_string(zip.size() - 30) +
                ": not a ZIP archive: no end of central directory record");
  std::string past = zip;
  past[past.size() - 3] = '\x7f';  // the directory's offset
  EXPECT_NE(message_of(past).find("the central directory lies past the end"), std::string::npos);
  std::string method = zip;
  const std::size_t central = zip.find("PK\x01\x02");
  method[central + 10] = 12;  // bzip2
  EXPECT_NE(message_of(method).find("compression method 12 (known: stored, deflated)"),
            std::string::npos)
      << message_of(method);
  std::string encrypted = zip;
  encrypted[central + 8] = 1;
  EXPECT_EQ(message_of(encrypted),
            "byte offset " + std::to_string(central) + ": entry 'R.npy' is encrypted");
  std::string corrupt = iotest::zip_bytes({{"R.npy", entry}}, true);
  corrupt[30 + 5 + 2] ^= 0x55;
  corrupt[30 + 5 + 3] ^= 0x55;
  EXPECT_NE(message_of(corrupt).find("'R' (unreadable (deflated data: "), std::string::npos)
      << message_of(corrupt);
  EXPECT_EQ(message_of(iotest::zip_bytes({{"notes.txt", "hello"}})),
            "no entry holds rotations (3x3xN, Nx3x3, Nx4, Nx3 or Nx9 real double or single); "
            "entries: 'notes.txt' (not a .npy entry)");
  EXPECT_EQ(message_of(iotest::zip_bytes({{"R.npy", entry.substr(0, 20)}})),
            "no entry holds rotations (3x3xN, Nx3x3, Nx4, Nx3 or Nx9 real double or single); "
            "entries: 'R' (unreadable (byte offset 20: truncated: the header says it is 118 "
            "bytes long, the file ends first))");
  ReadOptions o;
  o.weights_column = "w";
  const std::string bad_weights =
      iotest::zip_bytes({{"R.npy", entry}, {"w.npy", iotest::npy_bytes({1}, {-2.0})}});
  EXPECT_EQ(message_of(bad_weights, o), "weights entry 'w' element 0: negative weight -2");
  const std::string zero_weights =
      iotest::zip_bytes({{"R.npy", entry}, {"weight.npy", iotest::npy_bytes({1}, {0.0})}});
  EXPECT_EQ(message_of(zero_weights), "every weight in entry 'weight' is zero: nothing to average");
  const std::string int_weights = iotest::zip_bytes(
      {{"R.npy", entry},
       {"weights.npy",
        iotest::npy_header("{'descr': '<i8', 'fortran_order': False, 'shape': (1,), }", 1) +
            std::string(8, '\0')}});
  EXPECT_EQ(message_of(int_weights),
            "entry 'weights' is unreadable (byte offset 20: dtype '<i8': rotavg reads float64 "
            "or float32 ('<f8', '>f8', '<f4', '>f4')): its weights cannot be read (--weights "
            "none ignores it)");
  const std::string short_weights =
      iotest::zip_bytes({{"R.npy", entry}, {"weight.npy", iotest::npy_bytes({2}, {1.0, 1.0})}});
  EXPECT_EQ(message_of(short_weights),
            "weights entry 'weight' has shape 2: it needs one value per rotation (1)");
}

}  // namespace
