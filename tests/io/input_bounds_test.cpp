// What the reader refuses rather than reads wrongly or without bound: a
// deflated .npz entry that declares far more than its file can hold (refused
// before inflating), a v7.3 MAT-file variable whose MATLAB_class libmatio
// cannot read (h5py's NULLPAD string: refused naming the padding, not taken
// for an empty variable), and a quoted CSV field over several lines (refused
// at its opening quote).
#include <hdf5.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdio>

#include "io_test_util.hpp"
#include "npy_writer.hpp"

namespace {

using rotavg::io::ReadOptions;

// --- .npz: the declared size against the inflation budget ---

void put(std::string& out, std::uint64_t v, int n) {
  for (int k = 0; k < n; ++k) out += static_cast<char>((v >> (8 * k)) & 0xFF);
}

// Raw deflate of `bytes` ending in a full flush: byte-aligned and referring to
// nothing before it, so that copies of it may follow one another.
std::string deflate_flushed(z_stream& z, const std::string& bytes) {
  std::string out(deflateBound(&z, bytes.size()) + 64, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  deflate(&z, Z_FULL_FLUSH);
  out.resize(out.size() - z.avail_out);
  return out;
}

// A .npz of one deflated entry "R.npy": `header` then `copies` times `chunk`,
// deflated without ever holding the inflated bytes (which may be gigabytes).
std::string repeated_npz(const std::string& header, const std::string& chunk, std::size_t copies) {
  z_stream z{};
  deflateInit2(&z, 9, Z_DEFLATED, -MAX_WBITS, 9, Z_DEFAULT_STRATEGY);
  std::string body = deflate_flushed(z, header);
  const std::string piece = deflate_flushed(z, chunk);
  body.reserve(body.size() + piece.size() * copies + 16);
  for (std::size_t k = 0; k < copies; ++k) body += piece;
  char tail[16];
  z.next_in = nullptr;
  z.avail_in = 0;
  z.next_out = reinterpret_cast<Bytef*>(tail);
  z.avail_out = sizeof tail;
  deflate(&z, Z_FINISH);  // the final, empty block
  body.append(tail, sizeof tail - z.avail_out);
  deflateEnd(&z);
  const std::uint64_t size = header.size() + chunk.size() * copies;  // under 4 GiB: no ZIP64
  const std::string name = "R.npy";
  std::string out = "PK\x03\x04";
  put(out, 20, 2);
  put(out, 0, 2);
  put(out, 8, 2);
  put(out, 0, 4);
  put(out, 0, 4);  // CRC: the reader does not check it
  put(out, body.size(), 4);
  put(out, size, 4);
  put(out, name.size(), 2);
  put(out, 0, 2);
  out += name + body;
  const std::size_t dir_at = out.size();
  std::string central = "PK\x01\x02";
  put(central, 20, 2);
  put(central, 20, 2);
  put(central, 0, 2);
  put(central, 8, 2);
  put(central, 0, 4);
  put(central, 0, 4);
  put(central, body.size(), 4);
  put(central, size, 4);
  put(central, name.size(), 2);
  put(central, 0, 2);
  put(central, 0, 2);
  put(central, 0, 2);
  put(central, 0, 2);
  put(central, 0, 4);
  put(central, 0, 4);
  central += name;
  out += central;
  std::string end = "PK\x05\x06";
  put(end, 0, 4);
  put(end, 1, 2);
  put(end, 1, 2);
  put(end, central.size(), 4);
  put(end, dir_at, 4);
  put(end, 0, 2);
  return out + end;
}

std::string npy_zeros_npz(std::size_t rows, std::size_t columns) {
  const std::string header = iotest::npy_header(iotest::npy_dict({rows, columns}, {}), 1);
  const std::size_t chunk_rows = 20000;  // divides the row counts below
  return repeated_npz(header, std::string(chunk_rows * columns * 8, '\0'), rows / chunk_rows);
}

std::string npz_message(const std::string& zip) {
  try {
    rotavg::io::parse_rotations(zip, "bomb.npz", ReadOptions{});
  } catch (const rotavg::io::InputError& e) {
    return e.what();
  }
  return "read";
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ROTAVG_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define ROTAVG_TEST_SANITIZED 1
#endif
#endif

TEST(InputBounds, ADeflatedEntryDeclaringFarMoreThanItsFileIsRefusedBeforeInflating) {
  // The issue's file: 10^8 x 4 float64 zeros, 3.2 GB declared in 3.2 MB.
  const std::string bomb = npy_zeros_npz(100000000, 4);
  ASSERT_LT(bomb.size(), 8u << 20);
  const std::string header_bytes = "3200000128";
  const std::string said = npz_message(bomb);
  std::uint64_t deflated = 0;  // the local header's compressed size
  for (int k = 3; k >= 0; --k) deflated = deflated * 256 + static_cast<unsigned char>(bomb[18 + k]);
  EXPECT_EQ(said, "bomb.npz: entry 'R' (100000000x4, <f8): " + header_bytes +
                      " bytes deflated into " + std::to_string(deflated) +
                      ": rotavg inflates at most 256 MiB, or 64 times the deflated size, per "
                      "entry; save it with numpy.savez (stored, not compressed) to read it");

  // Refused before inflating: under a 1 GiB address space (the reader once
  // asked for the 3.2 GB at once and inflated them).
#ifndef ROTAVG_TEST_SANITIZED
  std::fflush(nullptr);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const rlimit limit{rlim_t(1) << 30, rlim_t(1) << 30};
    ::setrlimit(RLIMIT_AS, &limit);
    int code = 3;
    try {
      rotavg::io::parse_rotations(bomb, "bomb.npz", ReadOptions{});
    } catch (const rotavg::io::InputError& e) {
      code = std::string(e.what()).find("rotavg inflates at most") != std::string::npos ? 0 : 1;
    } catch (...) {
      code = 2;  // std::bad_alloc: it tried to hold the inflated bytes
    }
    ::_exit(code);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;
#endif

  // Under the budget, however repetitive: 10^6 rotation vectors (zeros, the
  // identity), 24 MB deflated into some 25 kB, are read.
  const std::string fine = npy_zeros_npz(1000000, 3);
  const rotavg::io::ReadResult r = rotavg::io::parse_rotations(fine, "fine.npz", ReadOptions{});
  EXPECT_EQ(r.set.size(), 1000000u);
  EXPECT_EQ(r.format, "npz rotvec (entry R)") << r.format;
}

// --- v7.3 MAT-files written with libhdf5, as h5py writes them ---

enum class ClassString { nullterm, nullpad, variable };

// A v7.3 MAT-file (HDF5 after a 512-byte user block holding MATLAB's header)
// with variable R: two rotation vectors (2x3 double), whose MATLAB_class
// attribute "double" is a string of the given kind.
void write_v73(const std::string& path, ClassString kind) {
  const hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  H5Pset_userblock(fcpl, 512);
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  const hsize_t dims[2] = {3, 2};  // HDF5 order: MATLAB's 2x3, column-major
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t set =
      H5Dcreate2(file, "R", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const double phi[6] = {0, 0, 0, 0, 0.1, 0.2};  // rows (0, 0, 0.1) and (0, 0, 0.2)
  H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, phi);
  const hid_t type = H5Tcopy(H5T_C_S1);
  const char* text = "double";
  if (kind == ClassString::variable) {
    H5Tset_size(type, H5T_VARIABLE);  // h5py's for a Python str
  } else {
    H5Tset_size(type, 6);
    H5Tset_strpad(type, kind == ClassString::nullpad ? H5T_STR_NULLPAD : H5T_STR_NULLTERM);
  }
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(set, "MATLAB_class", type, scalar, H5P_DEFAULT, H5P_DEFAULT);
  if (kind == ClassString::variable) {
    H5Awrite(attribute, type, &text);
  } else {
    H5Awrite(attribute, type, text);
  }
  H5Aclose(attribute);
  H5Sclose(scalar);
  H5Tclose(type);
  H5Dclose(set);
  H5Sclose(space);
  H5Fclose(file);
  H5Pclose(fcpl);
  std::string header = "MATLAB 7.3 MAT-file, written by rotavg's input_bounds_test";
  header.resize(116, ' ');
  header += std::string(8, '\0');
  header += std::string("\x00\x02", 2) + "IM";
  std::FILE* f = std::fopen(path.c_str(), "r+b");
  ASSERT_NE(f, nullptr);
  std::fwrite(header.data(), 1, header.size(), f);
  std::fclose(f);
}

std::string mat_message(const std::string& path, const ReadOptions& o = {}) {
  try {
    rotavg::io::read_rotations(path, o);
  } catch (const rotavg::io::InputError& e) {
    return e.what();
  }
  return "read";
}

TEST(InputBounds, AV73ClassAttributeLibmatioCannotReadIsNamedNotTakenForEmpty) {
  iotest::TempDir dir;
  // MATLAB's kind of string: the file itself is right.
  const std::string good = dir.path("nullterm.mat");
  write_v73(good, ClassString::nullterm);
  const rotavg::io::ReadResult r = rotavg::io::read_rotations(good);
  ASSERT_EQ(r.set.size(), 2u);
  EXPECT_NEAR(2.0 * std::acos(std::abs(r.set.rotations[1].w())), 0.2, 1e-12);

  const std::string fix =
      ", which libmatio cannot read; write it as a NULLTERM string (as MATLAB writes it; h5py: "
      "a type from h5py.h5t.C_S1 with set_strpad(h5py.h5t.STR_NULLTERM)) or save a v7 MAT-file";
  const std::string nullpad = dir.path("nullpad.mat");
  write_v73(nullpad, ClassString::nullpad);
  EXPECT_EQ(mat_message(nullpad),
            nullpad +
                ": no variable holds rotations (3x3xN, Nx3x3, Nx4, Nx3 or Nx9 real double or "
                "single); variables: 'R' (unreadable: its MATLAB_class attribute is a NULLPAD "
                "string" +
                fix + ")");
  ReadOptions o;
  o.variable = "R";
  EXPECT_EQ(mat_message(nullpad, o),
            nullpad +
                ": --variable R: variable 'R' is unreadable: its MATLAB_class attribute is a "
                "NULLPAD string" +
                fix + "; rotavg reads real double or single arrays");

  const std::string variable = dir.path("vlen.mat");
  write_v73(variable, ClassString::variable);
  EXPECT_NE(mat_message(variable).find(
                "'R' (unreadable: its MATLAB_class attribute is a variable-length string" + fix),
            std::string::npos)
      << mat_message(variable);
}

// --- a quoted field over several lines (RFC 4180) ---

TEST(InputBounds, AQuotedFieldOverSeveralLinesIsRefusedAtItsOpeningQuote) {
  ReadOptions o;
  o.label_column = "label";
  const std::string note =
      ": it does not close on its line (line breaks inside quoted fields are not supported)";
  const auto e =
      iotest::error_of("label,qw,qx,qy,qz\n\"a\",1,0,0,0\n  \"two\nlines\",1,0,0,0\n", o);
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.column, 3);
  EXPECT_EQ(e.message, "unterminated quote in field 1 (label)" + note);
  // Not a label: the same.
  const auto number = iotest::error_of("qw,qx,qy,qz\n\"1\n\",0,0,0\n", "quat-wxyz");
  EXPECT_EQ(number.line, 2);
  EXPECT_EQ(number.column, 1);
  EXPECT_EQ(number.message, "unterminated quote in field 1 (qw)" + note);
  // In the header.
  const auto header = iotest::error_of("\"the\nlabel\",qw,qx,qy,qz\na,1,0,0,0\n", o);
  EXPECT_EQ(header.line, 1);
  EXPECT_EQ(header.column, 1);
  EXPECT_EQ(header.message, "unterminated quote" + note);
  // A quote the file ends in is just unterminated.
  const auto last = iotest::error_of("label,qw,qx,qy,qz\n\"open,1,0,0,0", o);
  EXPECT_EQ(last.message, "unterminated quote in field 1 (label)");
  // Pairs of quotes inside a field are not its end.
  const auto doubled = iotest::error_of("label,qw,qx,qy,qz\n\"say \"\"hi\"\"\n\",1,0,0,0\n", o);
  EXPECT_EQ(doubled.message, "unterminated quote in field 1 (label)" + note);
}

}  // namespace
