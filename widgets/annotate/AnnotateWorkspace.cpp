#include "widgets/annotate/AnnotateWorkspace.h"
#include "widgets/annotate/AnnotationDocument.h"
#include "widgets/annotate/AnnotationWorkbench.h"
#include "widgets/annotate/LinkPickerDialog.h"

#include <QAction>
#include <QFutureWatcher>
#include <QToolBar>
#include <QtConcurrent>

namespace adarpg::widgets {
namespace {

struct LinkSampled {
  SampledLink link;
  QString error;
};

} // namespace

AnnotateWorkspace::AnnotateWorkspace(ModelLinkSource source, QWidget* window)
    : QObject(window), source_(std::move(source)), window_(window) {
  openModel_ = new QAction(this);
  openModel_->setObjectName(QStringLiteral("actionOpenModel"));
  openModel_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_U));
  connect(openModel_, &QAction::triggered, this, [this] { showLinkPicker(); });
  retranslate();
}

AnnotateWorkspace::~AnnotateWorkspace() = default;

void AnnotateWorkspace::retranslate() {
  openModel_->setText(tr("Open object/&URDF…"));
  openModel_->setToolTip(tr("Take a link of a URDF model or an object file as the part: pick it in the model's link "
                            "tree and sample its surface (%1)")
                             .arg(openModel_->shortcut().toString(QKeySequence::NativeText)));
}

AnnotationWorkbench* AnnotateWorkspace::workbench() {
  if (workbench_) return workbench_;
  workbench_ = new AnnotationWorkbench(window_);
  workbench_->hide(); // shown as the workspace's central widget
  // Beside the workbench's own Open cloud and Open part.
  if (auto* bar = workbench_->findChild<QToolBar*>()) {
    const QList<QAction*> actions = bar->actions();
    const qsizetype after = actions.indexOf(workbench_->action(QStringLiteral("openPart")));
    bar->insertAction(after >= 0 && after + 1 < actions.size() ? actions[after + 1] : nullptr, openModel_);
  }
  Q_EMIT workbenchMade(workbench_);
  return workbench_;
}

LinkPickerDialog* AnnotateWorkspace::showLinkPicker() {
  if (!picker_) {
    picker_ = new LinkPickerDialog(source_, window_);
    connect(picker_, &LinkPickerDialog::sampleRequested, this, &AnnotateWorkspace::sampleLink);
  }
  picker_->show();
  picker_->raise();
  return picker_;
}

bool AnnotateWorkspace::openPart(const PartCloud& cloud, const QString& what) {
  return workbench()->document()->openCloud(cloud, what);
}

void AnnotateWorkspace::sampleLink(const QString& model, const QString& link, const LinkSurfaceOptions& options) {
  AnnotationWorkbench* w = workbench();
  if (sampling_ || !source_) return;
  sampling_ = true;
  openModel_->setEnabled(false);
  const QString what = model + QLatin1Char(':') + link;
  w->showMessage(tr("Sampling link %1 of %2…").arg(link, model), false);
  auto* watcher = new QFutureWatcher<LinkSampled>(this);
  connect(watcher, &QFutureWatcher<LinkSampled>::finished, this, [this, watcher, what] {
    watcher->deleteLater();
    sampling_ = false;
    openModel_->setEnabled(true);
    const LinkSampled r = watcher->result();
    if (!r.error.isEmpty()) {
      workbench_->showMessage(r.error, true);
      Q_EMIT errorOccurred(tr("annotate"), r.error);
      return;
    }
    // A cloud the workbench refuses (too few points) says why in the panel itself.
    if (workbench_->document()->openCloud(r.link.cloud, what, QString::fromStdString(r.link.source))) {
      Q_EMIT message(tr("annotate"), tr("opened %1 (%2 points)").arg(what).arg(r.link.cloud.size()));
      Q_EMIT linkOpened(what);
    }
  });
  watcher->setFuture(
      QtConcurrent::run([sample = source_.sample, m = model.toStdString(), l = link.toStdString(), options] {
        LinkSampled r;
        try {
          r.link = sample(m, l, options);
        } catch (const std::exception& e) {
          r.error = QString::fromStdString(e.what());
        }
        return r;
      }));
}

} // namespace adarpg::widgets
