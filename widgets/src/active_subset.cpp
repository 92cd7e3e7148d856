#include "rotavg/widgets/active_subset.hpp"

#include <QAction>
#include <QActionGroup>
#include <QFileInfo>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QTableView>
#include <QUndoStack>

#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/core/request/option_table.hpp"
#include "rotavg/widgets/box_select.hpp"
#include "rotavg/widgets/data_panel.hpp"
#include "rotavg/widgets/equivalent_command.hpp"
#include "rotavg/widgets/methods_panel.hpp"
#include "rotavg/widgets/sample_model.hpp"
#include "rotavg/widgets/scene_view.hpp"
#include "rotavg/widgets/subset_job.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::widgets {

ActiveSubset::ActiveSubset(SceneView* view, MethodsPanel* methods, DataPanel* data, QWidget* window)
    : QObject(window),
      view_(view),
      methods_(methods),
      data_(data),
      model_(new SubsetModel(this)),
      job_(new SubsetJob(this)) {
  setObjectName("active_subset");
  data_->model()->set_subset(model_);
  build_menus(window);
  connect(model_, &SubsetModel::changed, this, &ActiveSubset::recompute);
  connect(model_, &SubsetModel::refused, this, [this, window](const QString& message) {
    emit status_changed(message);
    auto* box = new QMessageBox(QMessageBox::Information, tr("Subset unchanged"), message,
                                QMessageBox::Ok, window);
    box->setObjectName("subset_refused");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();  // window-modal, does not block the event loop
  });
  connect(job_, &SubsetJob::ready, this, &ActiveSubset::show_results);
  connect(job_, &SubsetJob::failed, this, [this](const QString& message) {
    emit status_changed(tr("Averaging the subset failed: %1").arg(message));
  });
  // The sample picked in the view or the table is the one Exclude Selected takes.
  connect(view_, &SceneView::sample_picked, model_,
          [this](std::size_t i) { model_->set_picked({i}); });
  connect(data_->table()->selectionModel(), &QItemSelectionModel::currentRowChanged, model_,
          [this](const QModelIndex& row) {
            if (row.isValid()) model_->set_picked({data_->model()->sample_of(row.row())});
          });
  // Shift+Ctrl-drag in the view: the samples in the box, marked there.
  auto* box = new BoxSelect(view_);
  connect(box, &BoxSelect::picked, this, [this](const std::vector<std::size_t>& rows) {
    view_->set_marked(rows);
    model_->set_picked(rows);
    emit status_changed(
        rows.empty() ? tr("Box selection cleared.")
                     : tr("%n sample(s) in the box: Samples ▸ Exclude Selected (Delete) or Keep "
                          "Only Selected.",
                          "", int(rows.size())));
  });
}

void ActiveSubset::build_menus(QWidget* window) {
  edit_ = new QMenu(tr("&Edit"), window);
  QAction* undo = model_->history()->createUndoAction(edit_, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = model_->history()->createRedoAction(edit_, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit_->addAction(undo);
  edit_->addAction(redo);

  samples_ = new QMenu(tr("&Samples"), window);
  samples_->setObjectName("samples_menu");
  const auto add = [this](const QString& text, const char* name, const QString& tip, auto slot) {
    QAction* a = samples_->addAction(text, model_, slot);
    a->setObjectName(name);
    a->setToolTip(tip);
    a->setStatusTip(tip);
    return a;
  };
  add(tr("Exclude &Flagged Outliers"), "exclude_flagged",
      tr("Leave out the samples the outlier column flags (of the samples averaged, level 0.01 "
         "for the whole set)"),
      &SubsetModel::exclude_flagged);
  QAction* picked = add(tr("Exclude &Selected Sample(s)"), "exclude_selected",
                        tr("Leave out the sample(s) picked in the view or the table"),
                        &SubsetModel::exclude_picked);
  picked->setShortcut(QKeySequence(Qt::Key_Delete));
  QAction* keep = add(tr("&Keep Only Selected Sample(s)"), "keep_selected",
                      tr("Average only the sample(s) picked in the view or the table"),
                      &SubsetModel::keep_only_picked);
  samples_->addSeparator();
  // The paper's step in test case 4, about the direction of Angle Direction.
  for (const bool positive : {true, false}) {
    QAction* a = samples_->addAction(positive ? tr("Keep &Positive Angles About the Axis")
                                              : tr("Keep &Negative Angles About the Axis"));
    a->setObjectName(positive ? "keep_positive_angle" : "keep_negative_angle");
    const QString tip =
        tr("Average only the samples turned %1 about the direction chosen in Angle Direction "
           "(the highlighted method's axis, the hinge axis or X,Y,Z; the paper's test case 4: "
           "rotavg average --angle-about ID|hinge-axis|X,Y,Z --%2)")
            .arg(positive ? tr("forwards") : tr("backwards"), positive ? "positive" : "negative");
    a->setToolTip(tip);
    a->setStatusTip(tip);
    connect(a, &QAction::triggered, model_,
            [this, positive] { model_->keep_angle_sign(angle_about(), positive); });
  }
  build_angle_menu(window);
  samples_->addSeparator();
  add(tr("&Include All"), "include_all", tr("Average every sample again"),
      &SubsetModel::include_all);
  QAction* invert = add(tr("In&vert Inclusion"), "invert_inclusion",
                        tr("Average the samples left out, and only those"), &SubsetModel::invert);
  const auto enable = [this, picked, keep, invert] {
    picked->setEnabled(!model_->picked().empty());
    keep->setEnabled(!model_->picked().empty());
    invert->setEnabled(!model_->all());  // with nothing left out, nothing to invert to
  };
  connect(model_, &SubsetModel::picked_changed, this, enable);
  connect(model_, &SubsetModel::changed, this, enable);
  enable();
}

void ActiveSubset::build_angle_menu(QWidget* window) {
  QMenu* menu = samples_->addMenu(tr("Angle &Direction"));
  menu->setObjectName("angle_direction");
  auto* group = new QActionGroup(menu);
  const auto choice = [&](const QString& text, const char* name, const QString& tip) {
    QAction* a = menu->addAction(text);
    a->setObjectName(name);
    a->setCheckable(true);
    a->setToolTip(tip);
    a->setStatusTip(tip);
    group->addAction(a);
    return a;
  };
  QAction* reference =
      choice(tr("The &Reference Method's Axis"), "angle_about_reference",
             tr("The axis of the highlighted method's average (--angle-about ID)"));
  QAction* hinge = choice(tr("The &Hinge Axis"), "angle_about_hinge",
                          tr("The fitted axis of a swing (--angle-about hinge-axis)"));
  QAction* direction = choice(tr("A D&irection X,Y,Z..."), "angle_about_direction",
                              tr("A direction of your own (--angle-about X,Y,Z)"));
  reference->setChecked(true);
  connect(reference, &QAction::triggered, this, [this] { set_angle_about(""); });
  connect(hinge, &QAction::triggered, this, [this] { set_angle_about("hinge-axis"); });
  connect(direction, &QAction::triggered, this, [this, window] {
    bool ok = false;
    const QString text =
        QInputDialog::getText(window, tr("Angle Direction"), tr("Direction X,Y,Z:"),
                              QLineEdit::Normal, QString::fromStdString(angle_about_), &ok);
    if (!ok || !set_angle_about(text.trimmed().toStdString())) set_angle_about(angle_about_);
  });
  // The check marks follow the choice, however it was made.
  connect(this, &ActiveSubset::angle_about_changed, this, [this, reference, hinge, direction] {
    (angle_about_.empty()           ? reference
     : angle_about_ == "hinge-axis" ? hinge
                                    : direction)
        ->setChecked(true);
  });
}

bool ActiveSubset::set_angle_about(const std::string& about) {
  if (!about.empty()) {
    try {  // the selection table's own check of --angle-about
      request::SelectionRequest r;
      request::find_option(request::selection_option_table(), "--angle-about")->set(r, about);
    } catch (const std::invalid_argument& e) {
      emit model_->refused(QString::fromUtf8(e.what()));
      emit angle_about_changed();
      return false;
    }
  }
  angle_about_ = about;
  emit angle_about_changed();
  return true;
}

std::string ActiveSubset::angle_about() const {
  return angle_about_.empty() ? methods_->current() : angle_about_;
}

void ActiveSubset::set_dataset(std::shared_ptr<const Dataset> data) {
  view_->set_marked({});
  results_ = std::make_shared<const std::vector<MethodResult>>(data->results);
  shown_included_.assign(data->input.set.size(), true);
  model_->set_dataset(std::move(data));  // changed(): recompute
  // Crossed in the view as in the table's outlier column (Display: outliers).
  if (const OutlierFlags* flags = model_->flags()) view_->scene().set_outliers(*flags);
}

bool ActiveSubset::busy() const { return job_->busy(); }

void ActiveSubset::recompute() {
  const auto data = model_->dataset();
  if (!data) return;
  if (model_->all() && !methods_->confidence_level()) {  // the data set's own results
    auto own = std::make_shared<SubsetOutcome>();
    own->results = data->results;
    own->flags = data->outliers;
    own->flags_note = data->outliers_note;
    if (!data->flagged)
      own->flags = outlier_flags_of(data->input.set, data->results, SubsetModel::kOutlierLevel,
                                    own->flags_note);
    show_results(own, model_->included());
    return;
  }
  if (!model_->all())
    emit status_changed(
        tr("Averaging %1 of %2 samples…").arg(model_->count()).arg(data->input.set.size()));
  job_->run({data, model_->included(), methods_->confidence_level()});
}

void ActiveSubset::show_results(const std::shared_ptr<const SubsetOutcome>& outcome,
                                const std::vector<bool>& included) {
  if (included != model_->included()) return;  // a newer subset is on its way
  results_ = std::shared_ptr<const std::vector<MethodResult>>(outcome, &outcome->results);
  // The flags of the samples averaged, as `rotavg average` gives them for this selection.
  model_->set_flags(outcome->flags, QString::fromStdString(outcome->flags_note));
  OutlierFlags none;  // no flags (ri-trim failed): no crosses
  none.flagged.assign(included.size(), 0);
  view_->scene().set_outliers(model_->flags() ? *model_->flags() : none);
  shown_included_ = included;
  methods_->set_results(*results_);
  data_->model()->set_results(results_);
  data_->model()->set_subset(model_);
  view_->scene().set_results(*results_);
  view_->scene().set_included(model_->all() ? std::vector<bool>{} : included);
  update_summary();
  if (!model_->all())
    emit status_changed(tr("%1 of %2 samples averaged.").arg(model_->count()).arg(included.size()));
  emit shown();
}

std::string ActiveSubset::selection_text() const {
  return request::selection_text(model_->command_line_options());
}

QString ActiveSubset::command_line() const {
  const auto data = model_->dataset();
  if (!data) return {};
  return shell_command("rotavg", average_arguments(QString::fromStdString(data->input.path),
                                                   data->options, model_->command_line_options()));
}

void ActiveSubset::update_summary() {
  const std::size_t n = model_->included().size();
  QString text = model_->all() ? tr("All %1 samples averaged.").arg(n)
                               : tr("%1 of %2 samples averaged (%3 excluded).")
                                     .arg(model_->count())
                                     .arg(n)
                                     .arg(n - model_->count());
  if (const OutlierFlags* f = model_->flags())
    text += tr(" %n flagged as outlier(s).", "", int(f->count));
  else
    text += " " + model_->flags_note() + ".";
  data_->set_subset(text, command_line(), model_->all());
}

}  // namespace rotavg::widgets
