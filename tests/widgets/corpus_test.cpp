// The GUI loads exactly what `rotavg average` loads: for every file of the
// reader's corpus (tests/fuzz/corpus, options from its first two bytes), for
// large files whose trouble sits near the old loader's 4 MiB chunk boundaries,
// and for inputs that are not regular files (not /dev/urandom: two reads of it
// differ), the window ends with the same data
// set as the command line reads, or with the command line's own error message.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "corpus_options.hpp"
#include "gui_test_util.hpp"
#include "test_support/read_file.hpp"

using namespace rotavg;

namespace {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

CliRun run_cli(const QString& path, const io::ReadOptions& o) {
  QStringList args{"average", path, "--json", "--methods", "rva,eu-svd"};
  for (const std::string& a : corpus::cli_args(o)) args << QString::fromStdString(a);
  const test_support::RunResult p = test::run(ROTAVG_CLI, args, 60000);
  CliRun r;
  if (p.timed_out) return r;
  r.exit_code = p.exit_code;
  r.out = p.out;
  r.err = p.err;
  return r;
}

// Opens `path` in the window as File > Open does and compares with the CLI;
// records in `loaded_sets` / `refusals` which way it went.
int loaded_sets = 0, refusals = 0;
void expect_same_as_cli(widgets::MainWindow& w, const QString& path, const io::ReadOptions& o) {
  SCOPED_TRACE(path.toStdString());
  QSignalSpy loaded(&w, &widgets::MainWindow::dataset_loaded);
  QSignalSpy failed(&w, &widgets::MainWindow::load_failed);
  w.open_file(path, o);
  ASSERT_TRUE(QTest::qWaitFor([&] { return loaded.count() + failed.count() > 0; }, 60000));
  ASSERT_TRUE(QTest::qWaitFor([&] { return !test::load_job(w)->busy(); }, 60000));
  const CliRun cli = run_cli(path, o);
  if (failed.count() > 0) {
    const std::string gui_error = failed.first().first().toString().toStdString();
    EXPECT_EQ(cli.exit_code, 2) << cli.err;
    EXPECT_TRUE(cli.out.empty()) << cli.out;
    EXPECT_EQ(cli.err, "rotavg: " + gui_error + "\n");
    EXPECT_NE(gui_error.find(path.toStdString()), std::string::npos) << gui_error;
    ++refusals;
    return;
  }
  ASSERT_EQ(cli.exit_code, 0) << "the GUI loaded what the CLI refused: " << cli.err;
  const auto data = test::dataset(w);
  ASSERT_TRUE(data);
  const RotationSet& set = data->input.set;
  const QJsonObject json = QJsonDocument::fromJson(QByteArray::fromStdString(cli.out)).object();
  const QJsonObject input = json["input"].toObject();
  EXPECT_EQ(std::size_t(input["count"].toInteger()), set.size());
  EXPECT_EQ(input["format"].toString().toStdString(), data->input.format);
  EXPECT_EQ(input["weighted"].toBool(), set.weighted());
  // Two averages as fingerprints of the whole set: the mean rotation vector and
  // the projected mean matrix (both weighted when the set is).
  for (const QJsonValue& m : json["methods"].toArray()) {
    const QJsonObject method = m.toObject();
    const std::string id = method["id"].toString().toStdString();
    const MethodResult* mine = data->result(id);
    ASSERT_NE(mine, nullptr) << id;
    const QJsonArray q = method["quat_wxyz"].toArray();
    if (q.size() != 4) {  // failed on both sides
      EXPECT_EQ(mine->status, Status::failed) << id;
      continue;
    }
    const double sign = q[0].toDouble() * mine->rotation.w() < 0 ? -1.0 : 1.0;
    const double got[4] = {mine->rotation.w(), mine->rotation.x(), mine->rotation.y(),
                           mine->rotation.z()};
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(sign * got[k], q[k].toDouble(), 1e-12) << id << k;
  }
  // And the tests' own call of the reader gives the window's set, row by row.
  const io::ReadResult direct = io::read_rotations(path.toStdString(), o);
  ASSERT_EQ(direct.set.size(), set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    ASSERT_EQ(direct.set.rotations[i].coeffs(), set.rotations[i].coeffs()) << i;
  }
  EXPECT_EQ(direct.set.weights, set.weights);
  EXPECT_EQ(direct.set.labels, set.labels);
  ++loaded_sets;
}

QString write_file(const QString& name, const std::string& bytes) {
  const QString path = test::temp_path(name);
  std::ofstream(path.toStdString(), std::ios::binary) << bytes;
  return path;
}

// Header-less rotation vectors past `bytes`, as `row`s.
std::string rows_past(std::size_t bytes, const std::string& row) {
  std::string text;
  text.reserve(bytes + row.size());
  while (text.size() < bytes) text += row;
  return text;
}

}  // namespace

TEST(Corpus, EveryCorpusFileLoadsInTheGuiAsInTheCli) {
  auto w = test::make_window();
  loaded_sets = refusals = 0;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ROTAVG_CORPUS_DIR)) {
    const std::string bytes = test_support::read_file(entry.path());
    const corpus::Case c = corpus::decode(bytes);
    const QString path =
        write_file(QString::fromStdString(entry.path().filename().string()), std::string(c.text));
    expect_same_as_cli(*w, path, c.options);
    ++files;
  }
  EXPECT_GE(files, 30);
  // Both kinds are there: good files that load, bad ones of every class.
  EXPECT_GE(loaded_sets, 12);
  EXPECT_GE(refusals, 20);
  EXPECT_EQ(loaded_sets + refusals, files);
}

// The old GUI loader cut files into 4 MiB chunks and guessed headers its own way.
TEST(Corpus, LargeFilesLoadInTheGuiAsInTheCli) {
  auto w = test::make_window();
  const std::size_t chunk = std::size_t(4) << 20;
  const std::string row = "0.1,0.2,0.3\n";
  // A bad line just after a chunk boundary of a header-less file.
  std::string bad = rows_past(chunk, row);
  bad.resize(chunk - chunk % row.size());
  bad += "0.1,O.2,0.3\n" + rows_past(100000, row);
  expect_same_as_cli(*w, write_file("boundary-bad.csv", bad), {});
  // A header-less file with labels in its first column.
  io::ReadOptions labelled;
  labelled.label_column = "1";
  expect_same_as_cli(*w, write_file("labels.csv", rows_past(chunk + 300000, "t7,0,0.1,0.2\n")),
                     labelled);
  // The same without --label: refused at its first field, in both.
  expect_same_as_cli(
      *w, write_file("labels-no-option.csv", rows_past(chunk + 1000, "t7,0,0.1,0.2\n")), {});
  // Weighted, with a header, over two chunks.
  io::ReadOptions weighted;
  weighted.weights_column = "weight";
  expect_same_as_cli(
      *w,
      write_file("weighted.csv", "rx,ry,rz,weight\n" + rows_past(chunk + 1000, "0.1,0.2,0.3,2\n")),
      weighted);
}

TEST(Corpus, InputsThatAreNotFilesGetTheCliMessage) {
  auto w = test::make_window();
  expect_same_as_cli(*w, QDir::tempPath(), {});  // a directory
  expect_same_as_cli(*w, test::temp_path("no-such-file.csv"), {});
  expect_same_as_cli(*w, "/dev/zero", {});
  expect_same_as_cli(*w, "/dev/null", {});
}
