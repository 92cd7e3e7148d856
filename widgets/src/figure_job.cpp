#include "rotavg/widgets/figure_job.hpp"

#include <QDir>
#include <QProcess>
#include <QTemporaryDir>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "rotavg/core/cancelled.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/io/write_rotations.hpp"

namespace rotavg::widgets {

namespace {
// Copies `from` into `to` through io::OutputFile, checking `cancel` between
// blocks: a cancelled or failed copy leaves `to` untouched.
void copy_into_place(const std::string& from, const std::string& to,
                     const std::atomic<bool>& cancel) {
  io::OutputFile out(to, "." + io::file_extension(to));
  {
    std::ifstream in(from, std::ios::binary);
    std::ofstream dst(out.temp_path(), std::ios::binary | std::ios::trunc);
    if (!in || !dst) throw io::OutputError(to + ": cannot write its temporary file");
    std::vector<char> block(1 << 20);
    while (in) {
      // out's destructor removes the temporary file.
      if (cancel) throw Cancelled();
      in.read(block.data(), std::streamsize(block.size()));
      dst.write(block.data(), in.gcount());
    }
    dst.flush();
    if (!dst || in.bad()) throw io::OutputError(to + ": write failed (disk full?)");
  }
  if (cancel) throw Cancelled();
  out.commit();
}

// The child's message without its program prefix, the temporary file named
// as the user's.
QString child_message(QString text, const QString& figure, const QString& path) {
  text = text.trimmed();
  if (text.startsWith("rotavg: ")) text = text.mid(8);
  text.replace(figure, path);
  return text.isEmpty() ? QObject::tr("the renderer stopped without saying why") : text;
}
}  // namespace

FigureJob::FigureJob(QObject* parent)
    : QObject(parent), worker_(this, [this](JobOutcome<bool> outcome) {
        if (stage_ == Stage::preparing)
          prepared(outcome);
        else
          saved(outcome);
      }) {}

FigureJob::~FigureJob() {
  if (process_) {
    process_->disconnect(this);
    process_->kill();
    process_->waitForFinished(5000);
  }
  // worker_'s destructor cancels a running step and waits for it.
}

void FigureJob::start(const QString& path, std::shared_ptr<const Dataset> data,
                      const FigureRequest& request) {
  if (busy()) throw std::logic_error("an export is already running");
  path_ = path;
  request_ = request;
  cancelled_ = false;
  tmp_ = std::make_unique<QTemporaryDir>(QDir::tempPath() + "/rotavg-figure-XXXXXX");
  if (!tmp_->isValid()) {
    const QString why = tmp_->errorString();
    tmp_.reset();
    emit failed(path_, tr("no temporary folder for the figure: %1").arg(why));
    return;
  }
  figure_ = tmp_->filePath(QString("figure.") + render::extension(request.format));
  stage_ = Stage::preparing;
  emit step_changed(tr("Preparing the data…"));
  const std::string csv = tmp_->filePath("data.csv").toStdString();
  worker_.run([data, csv](const std::atomic<bool>&) {
    io::write_rotations_file(csv, data->input.set, "quat-wxyz", "");
    return true;
  });
}

void FigureJob::prepared(const JobOutcome<bool>& outcome) {
  if (cancelled_ || outcome.cancelled || !outcome.value) {
    finish();
    if (cancelled_ || outcome.cancelled)
      emit cancelled();
    else
      emit failed(path_, outcome.message());
    return;
  }
  draw();
}

void FigureJob::draw() {
  QString program;
  try {
    program = render_program();
  } catch (const std::exception& e) {
    finish();
    emit failed(path_, QString::fromStdString(e.what()));
    return;
  }
  stage_ = Stage::drawing;
  emit step_changed(tr("Drawing the figure…"));
  process_ = new QProcess(this);
  process_->setProcessChannelMode(QProcess::SeparateChannels);
  process_->setStandardOutputFile(QProcess::nullDevice());
  connect(process_, &QProcess::finished, this, [this](int code, QProcess::ExitStatus status) {
    const QString err = QString::fromLocal8Bit(process_->readAllStandardError());
    process_->deleteLater();
    process_ = nullptr;
    if (cancelled_) {
      finish();
      emit cancelled();
    } else if (status != QProcess::NormalExit || code != 0) {
      finish();
      emit failed(path_, child_message(err, figure_, path_));
    } else {
      save();
    }
  });
  connect(process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
    if (e != QProcess::FailedToStart) return;  // the others end in finished()
    const QString why = process_->errorString();
    process_->deleteLater();
    process_ = nullptr;
    finish();
    emit failed(path_, tr("cannot run rotavg-render: %1").arg(why));
  });
  process_->start(program, render_arguments(tmp_->filePath("data.csv"), figure_, request_));
}

void FigureJob::save() {
  stage_ = Stage::saving;
  emit step_changed(tr("Saving…"));
  worker_.run(
      [from = figure_.toStdString(), to = path_.toStdString()](const std::atomic<bool>& cancel) {
        copy_into_place(from, to, cancel);
        return true;
      });
}

void FigureJob::saved(const JobOutcome<bool>& outcome) {
  finish();  // a cancel that came after the commit is too late: the file is there
  if (outcome.value)
    emit done(path_);
  else if (cancelled_ || outcome.cancelled)
    emit cancelled();
  else
    emit failed(path_, outcome.message());
}

void FigureJob::cancel() {
  if (!busy() || cancelled_) return;
  cancelled_ = true;
  worker_.cancel();
  emit step_changed(tr("Cancelling…"));
  if (process_) process_->kill();  // finished() follows
}

void FigureJob::finish() {
  stage_ = Stage::idle;
  tmp_.reset();  // removes the folder and whatever the child left in it
}

}  // namespace rotavg::widgets
