// `rotavg markers FILE -o rotations.csv`: a marker capture (C3D, TRC, marker
// CSV) as the rotation set of its rigid cluster, one rotation per frame with
// its time and the fit's RMS residual.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/input_options.hpp"
#include "cli/markers_list.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/io/read_markers.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/core/selection.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::cli {
namespace {

struct MarkersOptions {
  std::string path;
  io::ReadOptions read;
  std::string output;  // empty or "-": standard output
  std::string half;    // "X,Y,Z": keep the rotations whose rotation vector points along it
  bool list = false;   // list the labels, gaps and rigid clusters instead of fitting
};

void write_text(const std::string& output, const std::string& text) {
  if (output.empty() || output == "-") {
    std::cout << text;
  } else {
    io::write_output_file(output, text);
  }
}

// "X,Y,Z" as a non-zero direction.
Vec3 parse_direction(const std::string& text) {
  std::istringstream in(text);
  Vec3 v;
  char c1 = 0, c2 = 0;
  if (!(in >> v.x() >> c1 >> v.y() >> c2 >> v.z()) || c1 != ',' || c2 != ',' || !in.eof() ||
      !v.allFinite() || v.norm() == 0.0)
    throw UsageError("--half-along: expected a non-zero direction X,Y,Z, got '" + text + "'");
  return v;
}

// The paper's half of the swing (Section 4.5): rotations with a positive
// angle about `direction`, chosen by core's select_samples as --angle-about
// X,Y,Z --positive chooses them.
void keep_half(io::ReadResult& r, const Vec3& direction) {
  SampleSelection selection;
  selection.angle = AngleAbout{direction.normalized(), "", AngleSign::positive};
  SelectionResult kept;
  try {
    kept = select_samples(r.set, selection);
  } catch (const std::invalid_argument&) {
    throw UsageError("--half-along: no rotation has a positive angle about it");
  }
  io::ReadResult::MarkerSummary& m = *r.markers;
  std::vector<double> rms, time;
  for (const std::size_t i : kept.index) {
    rms.push_back(m.rms_mm[i]);
    time.push_back(m.time[i]);
  }
  m.rms_mm = std::move(rms);
  m.time = std::move(time);
  r.set = std::move(kept.subset);
}

std::string rotations_csv(const io::ReadResult& r, const std::string& half) {
  const io::ReadResult::MarkerSummary& m = *r.markers;
  std::string markers;
  for (const std::string& name : m.markers) markers += (markers.empty() ? "" : ",") + name;
  std::ostringstream out;
  std::string parent;
  for (const std::string& name : m.parent) parent += (parent.empty() ? "" : ",") + name;
  out << "# rotavg " << ROTAVG_VERSION << " markers " << r.path << " --markers " << markers
      << (parent.empty() ? "" : " --relative-to " + parent)
      << (half.empty() ? "" : " --half-along " + half) << '\n'
      << "# " << r.set.size() << " of " << m.frames << " frames kept, " << m.dropped
      << " dropped by the fit; rotation of the cluster "
      << (parent.empty() ? "" : "in the frame of " + parent + " ") << "relative to "
      << (parent.empty() ? "" : "the joint's ")
      << (r.markers->reference_first ? (parent.empty() ? "its first complete frame" : "first frame")
                                     : (parent.empty() ? "its mean pose" : "mean pose"))
      << "; time in s, rms_mm = the fit's RMS residual\n";
  if (!m.nonrigid.empty()) out << "# caveat: " << m.nonrigid << '\n';
  out << "time,qw,qx,qy,qz,rms_mm" << (r.set.weighted() ? ",weight" : "") << '\n';
  for (std::size_t i = 0; i < r.set.size(); ++i) {
    const Quat& q = r.set.rotations[i];
    out << significant(m.time[i], 10) << ',' << significant(q.w(), 17) << ','
        << significant(q.x(), 17) << ',' << significant(q.y(), 17) << ',' << significant(q.z(), 17)
        << ',' << significant(m.rms_mm[i], 6);
    if (r.set.weighted()) out << ',' << significant(r.set.weights[i], 6);
    out << '\n';
  }
  return out.str();
}

}  // namespace

void add_markers_command(CLI::App& app) {
  auto o = std::make_shared<MarkersOptions>();
  CLI::App* cmd = app.add_subcommand(
      "markers",
      "Turn marker trajectories (C3D, TRC, CSV of marker columns) into the rotation set of a "
      "rigid marker cluster: one least-squares rigid fit per frame.");
  cmd->footer(
      "Each frame's seen markers are fitted to the reference shape (Kabsch/Horn, det = +1);\n"
      "frames with fewer than 3 seen, non-collinear markers are dropped and counted. The\n"
      "output (CSV: time, qw, qx, qy, qz, rms_mm) reads back with `rotavg average`; `rotavg\n"
      "average FILE.c3d` does the same fit on the fly. Coordinates are taken in mm (the\n"
      "file's POINT:UNITS, TRC Units or a `# units: m` CSV comment are honoured).");
  read_as_data(cmd->add_option("FILE", o->path,
                               "Marker file: .c3d, .trc or CSV with NAME_x,NAME_y,NAME_z columns"),
               "the marker file")
      ->required();
  add_marker_options(*cmd, o->read);
  cmd->add_option("--weights", o->read.weights_column,
                  "fit: add a weight column 1/RMS^2 (inverse variance of each frame's fit; an RMS "
                  "below the median counts as the median)")
      ->type_name("fit|none")
      ->check(CLI::IsMember({"fit", "none"}));
  cmd->add_option("--half-along", o->half,
                  "Keep only the rotations with a positive angle about the direction X,Y,Z (the "
                  "paper's half of a swing, Section 4.5)")
      ->type_name("X,Y,Z");
  cmd->add_option("-o,--output", o->output,
                  "Write to FILE instead of standard output (through rotavg's atomic output "
                  "file)")
      ->type_name("FILE");
  cmd->add_flag("--list", o->list,
                "List the file's labels (grouped by subject prefix) with their gaps, the model "
                "outputs apart, and the rigid marker clusters found in the data, instead of "
                "fitting; choose one with --markers");
  cmd->callback([o]() {
    if (!o->output.empty() && o->output != "-") {
      try {
        io::check_output_path(o->output);
      } catch (const io::OutputError& e) {
        throw UsageError(std::string("-o ") + e.what());
      }
    }
    if (o->list) {
      const MarkerTrajectories data = io::read_markers(o->path);
      for (const std::string& w : data.warnings) std::cerr << "rotavg: warning: " << w << '\n';
      write_text(o->output, markers_list_text(o->path, data, survey_markers(data)));
      return;
    }
    const bool half = !o->half.empty();
    const Vec3 direction = half ? parse_direction(o->half) : Vec3(Vec3::Zero());
    io::ReadResult r = io::read_rotations(o->path, o->read);
    if (!r.markers)
      throw UsageError(o->path +
                       ": not a marker file (C3D, TRC or CSV of NAME_x,NAME_y,NAME_z "
                       "columns)");
    for (const std::string& w : r.warnings) std::cerr << "rotavg: warning: " << w << '\n';
    const std::size_t fitted = r.set.size();
    std::vector<double> rms = r.markers->rms_mm;
    std::nth_element(rms.begin(), rms.begin() + static_cast<std::ptrdiff_t>(rms.size() / 2),
                     rms.end());
    const double median_rms = rms[rms.size() / 2];
    if (half) keep_half(r, direction);
    write_text(o->output, rotations_csv(r, o->half));
    std::cerr << "rotavg: " << fitted << " of " << r.markers->frames << " frames fitted ("
              << r.markers->dropped << " dropped), " << r.markers->markers.size()
              << " markers, median RMS " << significant(median_rms, 3) << " mm ("
              << significant(100.0 * r.markers->rigidity, 2) << "% of the cluster's RMS radius)";
    if (half) std::cerr << "; " << r.set.size() << " in the half along " << o->half;
    std::cerr << '\n';
  });
}

}  // namespace rotavg::cli
