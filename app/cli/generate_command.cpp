// `rotavg generate case1|case2|case3|pendulum|pendulum-full|pendulum-markers`: the paper's
// test data sets (Sharf, Wolf & Rubin 2010, Section 4) as CSV on stdout or in a
// file, and test case 4's marker capture as C3D or TRC.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/whole_number_option.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/io/rotation_format.hpp"
#include "rotavg/core/io/write_markers.hpp"
#include "rotavg/core/io/write_rotations.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::cli {
namespace {

struct OutputOptions {
  std::string path;  // empty or "-": standard output
  std::string format = "quat-wxyz";
};

// A plain number, or a multiple of pi: "pi", "-pi/2", "2pi/3", "2*pi/3", "0.25pi".
// Its range (and inf, nan, 1e400) is validate()'s, which names the limit.
double parse_angle(const std::string& text, const char* option) {
  const auto fail = [&]() -> double {
    throw UsageError(std::string(option) + ": '" + text +
                     "' is not a number or multiple of pi (e.g. 0.785, pi/4, 2*pi/3)");
  };
  const auto number = [&](const std::string& s) {
    if (s.empty()) return fail();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) return fail();
    return v;
  };
  const std::size_t pi = text.find("pi");
  if (pi == std::string::npos) return number(text);
  std::string coef = text.substr(0, pi);
  if (!coef.empty() && coef.back() == '*') coef.pop_back();
  const double c = coef.empty() ? 1.0 : coef == "-" ? -1.0 : coef == "+" ? 1.0 : number(coef);
  const std::string rest = text.substr(pi + 2);
  if (rest.empty()) return c * kPi;
  if (rest[0] != '/') return fail();
  const double d = number(rest.substr(1));
  if (d == 0.0) return fail();
  return c * kPi / d;
}

// "x,y,z" with each entry as parse_angle accepts.
Vec3 parse_vec3(const std::string& text, const char* option) {
  Vec3 v;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 2) == (comma == std::string::npos))
      throw UsageError(std::string(option) + ": expected three comma-separated numbers, got '" +
                       text + "'");
    const std::size_t end = i < 2 ? comma : text.size();
    v[i] = parse_angle(text.substr(start, end - start), option);
    start = end + 1;
  }
  return v;
}

// The shortest text that reads back as exactly v (at most 17 digits).
std::string vec(const Vec3& v) {
  return round_trip_number(v.x()) + "," + round_trip_number(v.y()) + "," + round_trip_number(v.z());
}

// A generator's out-of-range parameter as a usage error naming the option, with the text
// the user typed when the option was given: "--theta 1e300: must be a finite angle ...".
template <typename F>
void naming_options(const CLI::App& cmd, F&& body) {
  try {
    body();
  } catch (const GeneratorParameterError& e) {
    const std::string option = "--" + e.parameter;
    const CLI::Option* opt = cmd.get_option_no_throw(option);
    const std::string value =
        opt && opt->count() > 0 && !opt->results().empty() ? opt->results().back() : e.value;
    throw UsageError(option + " " + value + ": " + e.requirement);
  }
}

// The ranges of validate() (generators.hpp), for the options' help.
const std::string kAngleRange = " (|value| <= " + round_trip_number(kMaxGeneratorAngle) + ")";
const std::string kCountHelp = ", 1 to " + std::to_string(kMaxGeneratedCount);

CLI::Option* add_count(CLI::App* cmd, const std::string& names, int& count,
                       const std::string& help) {
  return add_whole_number_option(*cmd, names, count, 1, kMaxGeneratedCount, help + kCountHelp)
      ->capture_default_str();
}

std::string range(double lo, double hi, const char* unit) {
  return " (" + round_trip_number(lo) + " to " + round_trip_number(hi) + (*unit ? " " : "") + unit +
         ")";
}

void add_output_options(CLI::App* cmd, OutputOptions& out) {
  cmd->add_option("-o,--output", out.path,
                  "Write to FILE instead of standard output (a file is replaced atomically, a "
                  "symbolic link written through, a FIFO or character device written in place)")
      ->type_name("FILE");
  cmd->add_option("--format", out.format,
                  "Output representation: " + io::rotation_format_list() + "; angles in radians")
      ->type_name("FORMAT")
      ->capture_default_str();
}

// Checks the format and the output path first, so a bad option fails before
// any work.
void check_format(const OutputOptions& out) {
  if (!io::is_writable_format(out.format))
    throw UsageError("--format: unknown output format '" + out.format + "' (" +
                     io::rotation_format_list() + ")");
  if (out.path.empty() || out.path == "-") return;
  try {
    io::check_output_path(out.path);
  } catch (const io::OutputError& e) {
    throw UsageError(std::string("-o ") + e.what());
  }
}

void write_output(const OutputOptions& out, const RotationSet& set, const std::string& comment) {
  if (out.path.empty() || out.path == "-") {
    io::write_rotations_csv(std::cout, set, out.format, comment);
    return;
  }
  try {
    io::write_rotations_file(out.path, set, out.format, comment);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());  // unwritable path: bad usage, exit code 2
  }
}

void add_case1(CLI::App& generate_cmd) {
  struct Options {
    OutputOptions out;
    int n = 50;
    std::string theta = "pi/4", alpha = "pi/3";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = generate_cmd.add_subcommand(
      "case1", "Test case 1 (Section 4.2): equal angles about axes on a cone around z");
  cmd->footer(
      "N rotations through THETA about n_i = [sin(ALPHA) cos(b_i), sin(ALPHA) sin(b_i),\n"
      "cos(ALPHA)], b_i = 2(i-1)pi/N. Every bi-invariant mean is about z, through the angle\n"
      "of Eq. 29: tan(mean/2) = cos(ALPHA) tan(THETA/2). Angles: a number or a multiple of\n"
      "pi such as pi/4 or 2*pi/3.");
  add_count(cmd, "-n,--count", o->n, "Number of rotations N");
  cmd->add_option("--theta", o->theta, "Rotation angle, radians (e.g. 0.785 or pi/4)" + kAngleRange)
      ->type_name("ANGLE")
      ->capture_default_str();
  cmd->add_option("--alpha", o->alpha, "Cone angle of the axes from z, radians" + kAngleRange)
      ->type_name("ANGLE")
      ->capture_default_str();
  add_output_options(cmd, o->out);
  cmd->callback([o, cmd]() {
    check_format(o->out);
    naming_options(*cmd, [&] {
      const double theta = parse_angle(o->theta, "--theta");
      const double alpha = parse_angle(o->alpha, "--alpha");
      const RotationSet set = generate_case1(o->n, theta, alpha);
      write_output(o->out, set,
                   "generate case1 --count " + std::to_string(o->n) + " --theta " +
                       round_trip_number(theta) + " --alpha " + round_trip_number(alpha) +
                       " (Sharf, Wolf & Rubin 2010, test case 1)");
    });
  });
}

void add_case2(CLI::App& generate_cmd) {
  struct Options {
    OutputOptions out;
    Case2Options p;  // defaults: the paper's
    std::string sigma, mean;
  };
  auto o = std::make_shared<Options>();
  o->sigma = round_trip_number(o->p.sigma);
  CLI::App* cmd = generate_cmd.add_subcommand(
      "case2", "Test case 2 (Section 4.3): random rotations scattered about a mean");
  cmd->footer(
      "N rotations R_i = Rbar exp(phi_i x) with Rbar = exp(MEAN x) and phi_i ~ N(0, SIGMA^2 I).\n"
      "The same seed gives the same data on every platform.");
  add_count(cmd, "-n,--count", o->p.count, "Number of rotations N");
  cmd->add_option("--sigma", o->sigma,
                  "Standard deviation of each component of phi_i, radians" +
                      range(0, kMaxGeneratorAngle, ""))
      ->type_name("ANGLE")
      ->capture_default_str();
  cmd->add_option("--mean", o->mean,
                  "Mean rotation vector X,Y,Z, radians (default: pi/5 [1,1,1]/sqrt(3), the "
                  "paper's; |X|, |Y|, |Z| <= " +
                      round_trip_number(kMaxGeneratorAngle) + ")")
      ->type_name("X,Y,Z");
  add_seed_option(*cmd, o->p.seed, "Random seed");
  add_output_options(cmd, o->out);
  cmd->callback([o, cmd]() {
    check_format(o->out);
    naming_options(*cmd, [&] {
      Case2Options p = o->p;
      p.sigma = parse_angle(o->sigma, "--sigma");
      if (!o->mean.empty()) p.mean_rotvec = parse_vec3(o->mean, "--mean");
      const RotationSet set = generate_case2(p);
      write_output(o->out, set,
                   "generate case2 --count " + std::to_string(p.count) + " --sigma " +
                       round_trip_number(p.sigma) + " --mean " + vec(p.mean_rotvec) + " --seed " +
                       std::to_string(p.seed) + " (Sharf, Wolf & Rubin 2010, test case 2)");
    });
  });
}

void add_case3(CLI::App& generate_cmd) {
  auto o = std::make_shared<OutputOptions>();
  CLI::App* cmd = generate_cmd.add_subcommand(
      "case3", "Test case 3 (Section 4.4): pi/3 about x, pi/2 about y, pi about z");
  cmd->footer(
      "Large rotations about orthogonal axes, where the Euclidean and Riemannian means differ\n"
      "most and Ri-M's principal logarithm fails.");
  add_output_options(cmd, *o);
  cmd->callback([o]() {
    check_format(*o);
    write_output(*o, generate_case3(), "generate case3 (Sharf, Wolf & Rubin 2010, test case 3)");
  });
}

// The pendulum's parameters, shared by `pendulum` and `pendulum-markers`.
struct PendulumArgs {
  PendulumOptions p;
  std::string axis, amplitude, offset, phase;

  explicit PendulumArgs(const PendulumOptions& d)
      : p(d),
        amplitude(round_trip_number(d.amplitude_rad)),
        offset(round_trip_number(d.offset_rad)),
        phase(round_trip_number(d.phase_rad)) {}

  void add_to(CLI::App* cmd) {
    add_seed_option(*cmd, p.seed, "Random seed of the marker noise");
    add_count(cmd, "--frames", p.frames, "Number of frames simulated");
    cmd->add_option("--rate", p.rate_hz, "Frame rate" + range(kMinFrameRate, kMaxFrameRate, "Hz"))
        ->capture_default_str();
    cmd->add_option("--axis", axis,
                    "Hinge axis X,Y,Z, normalised (default: the paper's [0.06137,-0.99338,"
                    "-0.09713]; |X|, |Y|, |Z| <= " +
                        round_trip_number(kMaxGeneratorAngle) +
                        ", length >= " + round_trip_number(kMinAxisLength) + ")")
        ->type_name("X,Y,Z");
    cmd->add_option("--amplitude", amplitude, "Initial swing amplitude, radians" + kAngleRange)
        ->type_name("ANGLE")
        ->capture_default_str();
    cmd->add_option("--offset", offset, "Centre of the swing, radians" + kAngleRange)
        ->type_name("ANGLE")
        ->capture_default_str();
    cmd->add_option("--frequency", p.frequency_hz,
                    "Swing frequency" + range(0, kMaxGeneratorFrequency, "Hz"))
        ->capture_default_str();
    cmd->add_option("--phase", phase, "Swing phase at t = 0, radians" + kAngleRange)
        ->type_name("ANGLE")
        ->capture_default_str();
    cmd->add_option(
           "--decay", p.decay_time_s,
           "Amplitude decay time (above 0, at most " + round_trip_number(kMaxDecayTime) + " s)")
        ->capture_default_str();
    cmd->add_option("--rod-length", p.rod_length_m,
                    "Hinge to mass at rest (above 0, at most " +
                        round_trip_number(kMaxGeneratorLength) + " m)")
        ->capture_default_str();
    cmd->add_option("--spring-amplitude", p.spring_amplitude_m,
                    "Oscillation of the mass along the rod" + range(0, kMaxGeneratorLength, "m"))
        ->capture_default_str();
    cmd->add_option("--spring-frequency", p.spring_frequency_hz,
                    "Frequency of that oscillation" + range(0, kMaxGeneratorFrequency, "Hz"))
        ->capture_default_str();
    cmd->add_option(
           "--noise", p.marker_noise_m,
           "Standard deviation of each marker coordinate" + range(0, kMaxGeneratorLength, "m"))
        ->capture_default_str();
  }

  PendulumOptions resolve() const {
    PendulumOptions r = p;
    if (!axis.empty()) r.hinge_axis = parse_vec3(axis, "--axis");
    r.amplitude_rad = parse_angle(amplitude, "--amplitude");
    r.offset_rad = parse_angle(offset, "--offset");
    r.phase_rad = parse_angle(phase, "--phase");
    return r;
  }

  static std::string describe(const PendulumOptions& p) {
    std::ostringstream c;
    c << " --seed " << p.seed << " --frames " << p.frames << " --rate "
      << round_trip_number(p.rate_hz) << " --axis " << vec(p.hinge_axis) << " --amplitude "
      << round_trip_number(p.amplitude_rad) << " --offset " << round_trip_number(p.offset_rad)
      << " --frequency " << round_trip_number(p.frequency_hz) << " --phase "
      << round_trip_number(p.phase_rad) << " --decay " << round_trip_number(p.decay_time_s)
      << " --rod-length " << round_trip_number(p.rod_length_m) << " --spring-amplitude "
      << round_trip_number(p.spring_amplitude_m) << " --spring-frequency "
      << round_trip_number(p.spring_frequency_hz) << " --noise "
      << round_trip_number(p.marker_noise_m);
    return c.str();
  }
};

// `generate pendulum` (the paper's positive half, or every frame with --all-frames)
// and `generate pendulum-full` (every frame): one simulation, two defaults.
void add_pendulum_set(CLI::App& generate_cmd, const char* name, const char* description,
                      const char* footer, bool full) {
  struct Options {
    OutputOptions out;
    PendulumArgs args{PendulumOptions{}};
    bool all = false;
  };
  auto o = std::make_shared<Options>();
  if (full) o->args = PendulumArgs(pendulum_full_options());
  CLI::App* cmd = generate_cmd.add_subcommand(name, description);
  cmd->footer(footer);
  o->args.add_to(cmd);
  if (!full) cmd->add_flag("--all-frames", o->all, "Keep the frames with negative angle too");
  add_output_options(cmd, o->out);
  cmd->callback([o, name, full, cmd]() {
    check_format(o->out);
    naming_options(*cmd, [&] {
      PendulumOptions p = o->args.resolve();
      p.positive_only = !(full || o->all);
      const RotationSet set = generate_pendulum(p);
      std::ostringstream c;
      c << "generate " << name << PendulumArgs::describe(p) << (o->all ? " --all-frames" : "")
        << "\n"
        << set.size() << " of " << p.frames
        << " frames (simulated Sharf, Wolf & Rubin 2010 test case 4); time and label = time in s";
      write_output(o->out, set, c.str());
    });
  });
}

void add_pendulum(CLI::App& generate_cmd) {
  add_pendulum_set(
      generate_cmd, "pendulum",
      "Test case 4 (Section 4.5) simulated: marker-based pendulum rotations",
      "A rod swings about a hinge while a mass on springs oscillates along it; five markers\n"
      "on the mass are measured with Gaussian noise at RATE Hz, and each frame's rotation is a\n"
      "least-squares rigid fit of the markers. Swing angle: OFFSET + AMPLITUDE exp(-t/DECAY)\n"
      "cos(2 pi FREQUENCY t + PHASE). Only frames with a positive angle are kept (the paper's\n"
      "right half: about 2090 of 4000). The time column (and the label) is the frame time in\n"
      "seconds. `generate pendulum-full` keeps every frame.",
      false);
}

// The full capture: both halves of the swing, every frame, with its time.
void add_pendulum_full(CLI::App& generate_cmd) {
  add_pendulum_set(
      generate_cmd, "pendulum-full",
      "Test case 4 (Section 4.5) simulated, the full capture: every frame of the pendulum, "
      "both halves of the swing, with time",
      "The pendulum of `generate pendulum` with no frame dropped (4000 frames at 500 Hz by\n"
      "default): the data the paper's study starts from (Fig. 3). The time column (and the\n"
      "label) is the frame time in seconds. The hinge axis: `rotavg average FILE --methods\n"
      "all,hinge-axis`.",
      true);
}

void add_pendulum_markers(CLI::App& generate_cmd) {
  struct Options {
    PendulumMarkerOptions m;
    PendulumArgs args{PendulumMarkerOptions{}.pendulum};
    std::string format, path;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = generate_cmd.add_subcommand(
      "pendulum-markers",
      "Test case 4 (Section 4.5) simulated as the capture: the pendulum's five marker "
      "trajectories as a C3D or TRC file");
  cmd->footer(
      "The pendulum of `generate pendulum`, written as the marker file a capture system would\n"
      "give: markers M1..M5 in mm at RATE Hz with Gaussian noise, one marker missing in about\n"
      "GAPS of the frames. `rotavg markers FILE` turns it into rotations relative to the\n"
      "capture's mean pose.");
  o->args.add_to(cmd);
  cmd->add_option("--gaps", o->m.gap_fraction,
                  "Fraction of frames with one marker missing (0 to 1)")
      ->capture_default_str();
  cmd->add_option("--format", o->format,
                  "c3d (Intel, float) or trc (default: from the -o extension, else trc)")
      ->type_name("c3d|trc")
      ->check(CLI::IsMember({"c3d", "trc"}));
  cmd->add_option("-o,--output", o->path,
                  "Write to FILE instead of standard output (replaced atomically)")
      ->type_name("FILE");
  cmd->callback([o, cmd]() {
    std::string format = o->format;
    if (format.empty()) format = io::file_extension(o->path) == "c3d" ? "c3d" : "trc";
    const bool to_stdout = o->path.empty() || o->path == "-";
    if (!to_stdout) {
      try {
        io::check_output_path(o->path);
      } catch (const io::OutputError& e) {
        throw UsageError(std::string("-o ") + e.what());
      }
    }
    PendulumMarkerOptions m = o->m;
    MarkerTrajectories data;
    naming_options(*cmd, [&] {
      m.pendulum = o->args.resolve();
      data = generate_pendulum_markers(m);
    });
    const std::string name = to_stdout ? "pendulum-markers.trc" : o->path;
    const std::string bytes = format == "c3d"
                                  ? io::c3d_bytes(data)
                                  : io::trc_text(data, name.substr(name.rfind('/') + 1));
    if (to_stdout) {
      std::cout << bytes << std::flush;
    } else {
      io::write_output_file(o->path, bytes);
    }
  });
}

}  // namespace

void add_generate_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "generate",
      "Write a data set of the paper's test cases (Sharf, Wolf & Rubin 2010, Section 4).");
  cmd->require_subcommand(1);
  cmd->footer(
      "Run `rotavg generate CASE --help` for a case's parameters; defaults are the paper's.\n"
      "Output: CSV with a header (quat-wxyz unless --format), on stdout unless -o FILE.");
  add_case1(*cmd);
  add_case2(*cmd);
  add_case3(*cmd);
  add_pendulum(*cmd);
  add_pendulum_full(*cmd);
  add_pendulum_markers(*cmd);
}

}  // namespace rotavg::cli
