#include "widgets/annotate/AnnotationWorkbench.h"
#include "widgets/annotate/AnnotationDocument.h"
#include "widgets/annotate/AnnotationView.h"
#include "widgets/annotate/BoxFields.h"
#include "widgets/annotate/RetrainCompare.h"
#include "widgets/views/VtkView.h"

#include "core/affordance/BoxFit.h"
#include "core/affordance/BoxGeometry.h"
#include "core/affordance/DatasetFolder.h"
#include "core/affordance/PartShapes.h"
#include "core/common/Error.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTimer>
#include <QToolBar>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace adarpg::widgets {

AnnotationWorkbench::AnnotationWorkbench(QWidget* parent) : QWidget(parent), doc_(new AnnotationDocument(this)) {
  setObjectName("annotationWorkbench");
  auto* bar = new QToolBar(tr("Annotation"), this);
  auto add = [&](const QString& name, const QString& text, const QKeySequence& key) {
    auto* a = bar->addAction(text);
    a->setObjectName(name);
    a->setShortcut(key);
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    addAction(a);
    return a;
  };
  QAction* open = add("open", tr("Open cloud..."), QKeySequence::Open);
  QAction* openPart = add("openPart", tr("Open part..."), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  bar->addSeparator();
  QAction* fit = add("fit", tr("Fit box"), QKeySequence(Qt::Key_F));
  face_ = new QComboBox(this);
  face_->setToolTip(tr("Box face that is the affordance surface (keys 1-6)"));
  for (int f = 0; f < kBoxFaces; ++f) face_->addItem(QString::fromStdString(boxFaceName(f)), f);
  bar->addWidget(face_);
  for (int f = 0; f < kBoxFaces; ++f) {
    QAction* a = add("face" + QString::fromStdString(boxFaceName(f)),
                     tr("Face %1").arg(QString::fromStdString(boxFaceName(f))), QKeySequence(Qt::Key_1 + f));
    bar->removeAction(a); // reached by key and the combo, not as six more buttons
    connect(a, &QAction::triggered, this, [this, f] { doc_->chooseFace(f); });
  }
  bar->addSeparator();
  auto* modes = new QActionGroup(this);
  modes->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
  QAction* brushOn = add("brushOn", tr("Brush: add"), QKeySequence(Qt::Key_B));
  QAction* brushOff = add("brushOff", tr("Brush: remove"), QKeySequence(Qt::Key_E));
  for (QAction* a : {brushOn, brushOff}) {
    a->setCheckable(true);
    modes->addAction(a);
  }
  radius_ = new QSpinBox(this);
  radius_->setRange(2, 200);
  radius_->setValue(15);
  radius_->setSuffix(tr(" px"));
  radius_->setToolTip(tr("Brush radius on the screen"));
  bar->addWidget(radius_);
  bar->addSeparator();
  QAction* undo = doc_->undoStack()->createUndoAction(this, tr("Undo"));
  undo->setObjectName("undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = doc_->undoStack()->createRedoAction(this, tr("Redo"));
  redo->setObjectName("redo");
  // Ctrl+Shift+Z on every platform theme, beside the theme's own redo key.
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(QKeySequence::Redo)});
  for (QAction* a : {undo, redo}) {
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    bar->addAction(a);
    addAction(a);
  }
  bar->addSeparator();
  QAction* save = add("save", tr("Save part"), QKeySequence::Save);
  QAction* retrain = add("retrain", tr("Retrain and compare…"), QKeySequence());
  retrain->setToolTip(tr("Train the part affordance model on this part set, then compare it with the weights in use"));

  view_ = new AnnotationView(this);
  view_->vtkView()->installEventFilter(this);
  wheelSettle_ = new QTimer(this);
  wheelSettle_->setSingleShot(true);
  wheelSettle_->setInterval(300);
  connect(wheelSettle_, &QTimer::timeout, this, [this] {
    if (drag_ == Drag::None) view_->setInteracting(false);
  });

  // The side panel: target, counts, messages, the part set.
  category_ = new QComboBox(this);
  category_->setEditable(true);
  for (const auto& cc : trainingCategories()) category_->addItem(QString::fromUtf8(cc.category));
  category_->setCurrentIndex(-1);
  category_->setToolTip(tr("One of the paper's eleven categories, or type a new one"));
  kind_ = new QLineEdit(this);
  kind_->setPlaceholderText(tr("handle, cap, knob, ..."));
  folder_ = new QLineEdit(this);
  folder_->setPlaceholderText(tr("part set folder"));
  auto* browse = new QPushButton(tr("Choose..."), this);
  auto* folderRow = new QHBoxLayout;
  folderRow->addWidget(folder_);
  folderRow->addWidget(browse);
  counts_ = new QLabel(this);
  counts_->setObjectName("annotationCounts");
  message_ = new QLabel(this);
  message_->setObjectName("annotationMessage");
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* form = new QFormLayout;
  form->addRow(tr("Category"), category_);
  form->addRow(tr("Kind"), kind_);
  form->addRow(tr("Part set"), folderRow);
  form->addRow(tr("Labels"), counts_);
  boxFields_ = new BoxFields(this);
  form->addRow(tr("Box"), boxFields_);

  filter_ = new QLineEdit(this);
  filter_->setPlaceholderText(tr("filter by category or kind"));
  tree_ = new QTreeWidget(this);
  tree_->setObjectName("annotationDataset");
  tree_->setHeaderLabels({tr("Part"), tr("Category"), tr("Kind"), tr("Positive / points")});
  tree_->setRootIsDecorated(false);
  tree_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  perCategory_ = new QLabel(this);
  perCategory_->setWordWrap(true);
  auto* openEntry = new QPushButton(tr("Open"), this);
  auto* deleteEntry = new QPushButton(tr("Delete"), this);
  auto* refreshEntries = new QPushButton(tr("Refresh"), this);
  auto* entryRow = new QHBoxLayout;
  entryRow->addWidget(openEntry);
  entryRow->addWidget(deleteEntry);
  entryRow->addWidget(refreshEntries);
  entryRow->addStretch();

  auto* side = new QWidget(this);
  auto* sideLayout = new QVBoxLayout(side);
  sideLayout->addLayout(form);
  sideLayout->addWidget(message_);
  sideLayout->addWidget(new QLabel(tr("Part set"), side));
  sideLayout->addWidget(filter_);
  sideLayout->addWidget(tree_, 1);
  sideLayout->addLayout(entryRow);
  sideLayout->addWidget(perCategory_);
  auto* split = new QSplitter(this);
  split->addWidget(view_);
  split->addWidget(side);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(bar);
  layout->addWidget(split, 1);

  connect(doc_, &AnnotationDocument::opened, this, &AnnotationWorkbench::opened);
  connect(doc_, &AnnotationDocument::changed, this, &AnnotationWorkbench::refresh);
  // The box widget: every step of a drag relabels, its end is one undo step.
  connect(view_, &AnnotationView::boxDragged, doc_, &AnnotationDocument::previewBox);
  connect(view_, &AnnotationView::boxDropped, doc_, &AnnotationDocument::setBox);
  connect(boxFields_, &BoxFields::edited, doc_, &AnnotationDocument::setBox);
  connect(doc_, &AnnotationDocument::failed, this, [this](const QString& m) { showMessage(m, true); });
  connect(doc_, &AnnotationDocument::saved, this, [this](const QString& path) {
    showMessage(tr("Saved %1").arg(path), false);
    refreshDataset();
  });
  connect(open, &QAction::triggered, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open part cloud"), QString(),
                                                   tr("Point clouds (*.ply *.pcd);;All files (*)"));
    if (!f.isEmpty()) doc_->openCloudFile(f);
  });
  connect(openPart, &QAction::triggered, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open a part of a part set"), folder_->text(),
                                                   tr("Part JSON (*.json)"));
    if (f.isEmpty()) return;
    const QFileInfo fi(f);
    setDatasetFolder(fi.absolutePath());
    doc_->openDatasetPart(fi.absolutePath(), fi.fileName());
  });
  connect(fit, &QAction::triggered, doc_, &AnnotationDocument::fitBox);
  retrain_ = new RetrainCompare(this);
  connect(retrain_, &RetrainCompare::weightsChosen, this, &AnnotationWorkbench::affordanceWeightsChosen);
  connect(retrain, &QAction::triggered, this, [this] {
    const QString dir = folder_->text().trimmed();
    if (dir.isEmpty() || !QDir(dir).exists())
      showMessage(tr("Choose the part set folder to train on first"), true);
    else
      retrain_->open(dir);
  });
  connect(face_, QOverload<int>::of(&QComboBox::activated), this, [this](int i) { doc_->chooseFace(i); });
  connect(save, &QAction::triggered, this, [this] {
    applyTarget();
    doc_->save();
  });
  connect(brushOn, &QAction::toggled, this, [this, brushOff](bool on) {
    brushMode_ = on ? 1 : brushOff->isChecked() ? -1 : 0;
  });
  connect(brushOff, &QAction::toggled, this, [this, brushOn](bool on) {
    brushMode_ = on ? -1 : brushOn->isChecked() ? 1 : 0;
  });
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Part set folder"), folder_->text());
    if (!d.isEmpty()) setDatasetFolder(d);
  });
  connect(folder_, &QLineEdit::editingFinished, this, &AnnotationWorkbench::refreshDataset);
  connect(filter_, &QLineEdit::textChanged, this, [this](const QString& text) {
    for (int i = 0; i < tree_->topLevelItemCount(); ++i) {
      QTreeWidgetItem* it = tree_->topLevelItem(i);
      it->setHidden(!text.isEmpty() && !it->text(1).contains(text, Qt::CaseInsensitive) &&
                    !it->text(2).contains(text, Qt::CaseInsensitive));
    }
  });
  connect(refreshEntries, &QPushButton::clicked, this, &AnnotationWorkbench::refreshDataset);
  connect(openEntry, &QPushButton::clicked, this, [this] {
    if (QTreeWidgetItem* it = tree_->currentItem()) doc_->openDatasetPart(folder_->text(), it->text(0));
  });
  connect(tree_, &QTreeWidget::itemActivated, this,
          [this](QTreeWidgetItem* it) { doc_->openDatasetPart(folder_->text(), it->text(0)); });
  connect(deleteEntry, &QPushButton::clicked, this, [this] {
    QTreeWidgetItem* it = tree_->currentItem();
    if (!it) return;
    try {
      removePart(folder_->text().toStdString(), it->text(0).toStdString());
      showMessage(tr("Deleted %1").arg(it->text(0)), false);
    } catch (const Error& e) {
      showMessage(QString::fromStdString(e.what()), true);
    }
    refreshDataset();
  });
  refresh();
}

AnnotationWorkbench::~AnnotationWorkbench() = default;

QAction* AnnotationWorkbench::action(const QString& name) const { return findChild<QAction*>(name); }

QLineEdit* AnnotationWorkbench::categoryEdit() const { return category_->lineEdit(); }

void AnnotationWorkbench::openCloud(const PartCloud& cloud, const QString& what) { doc_->openCloud(cloud, what); }

void AnnotationWorkbench::setDatasetFolder(const QString& dir) {
  folder_->setText(dir);
  refreshDataset();
}

QString AnnotationWorkbench::countsText() const { return counts_->text(); }
QString AnnotationWorkbench::messageText() const { return message_->text(); }

void AnnotationWorkbench::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? "color: #d04040;" : QString());
}

void AnnotationWorkbench::applyTarget() { doc_->setTarget(folder_->text(), category_->currentText(), kind_->text()); }

void AnnotationWorkbench::refresh() {
  const bool open = doc_->isOpen();
  for (const char* name : {"fit", "brushOn", "brushOff", "save"})
    if (QAction* a = action(name)) a->setEnabled(open);
  face_->setEnabled(open);
  if (!open) {
    boxFields_->setEnabled(false);
    counts_->setText(tr("no part open"));
    view_->clear();
    return;
  }
  const AnnotationSession& s = doc_->session();
  counts_->setText(tr("positives %1, negatives %2").arg(s.positives()).arg(s.negatives()));
  if (s.face() >= 0) face_->setCurrentIndex(s.face());
  if (!s.problem().empty())
    showMessage(QString::fromStdString(s.problem()), true);
  else if (message_->styleSheet().contains("d04040"))
    showMessage(tr("%1 open").arg(doc_->what()), false);
  if (doc_->replacing().isEmpty() && !doc_->what().isEmpty() && message_->text().isEmpty())
    showMessage(tr("%1 open").arg(doc_->what()), false);
  if (!doc_->category().isEmpty() && category_->currentText().isEmpty()) category_->setCurrentText(doc_->category());
  if (!doc_->kind().isEmpty() && kind_->text().isEmpty()) kind_->setText(doc_->kind());
  boxFields_->setBox(s.part().box);
  view_->showSession(s);
}

void AnnotationWorkbench::opened() {
  // Framed when the part opens, not after every edit; its points are uploaded once.
  const PartBox& b = doc_->session().part().box;
  view_->camera().frame(b.pose * b.local.center(), b.local.sizes().norm() / 2);
  view_->setCloud(doc_->session().part().cloud);
}

void AnnotationWorkbench::refreshDataset() {
  tree_->clear();
  perCategory_->clear();
  const QString dir = folder_->text();
  if (dir.isEmpty() || !QDir(dir).exists()) return;
  try {
    const auto entries = listDataset(dir.toStdString());
    for (const auto& e : entries) {
      auto* it = new QTreeWidgetItem(tree_);
      it->setText(0, QString::fromStdString(e.json));
      it->setText(1, QString::fromStdString(e.category));
      it->setText(2, QString::fromStdString(e.kind));
      it->setText(3, e.error.empty() ? QString("%1 / %2").arg(e.positives).arg(e.points) : tr("error"));
      if (!e.error.empty()) {
        it->setToolTip(0, QString::fromStdString(e.error));
        it->setForeground(3, QColor(208, 64, 64));
        showMessage(QString::fromStdString(e.error), true);
      }
    }
    const auto counts = categoryCounts(entries);
    QStringList lines;
    for (const auto& cc : trainingCategories()) {
      const auto it = counts.find(cc.category);
      lines << tr("%1 %2 (paper %3)")
                   .arg(QString::fromUtf8(cc.category))
                   .arg(it == counts.end() ? 0 : it->second)
                   .arg(cc.count);
    }
    for (const auto& [c, n] : counts) {
      bool paper = false;
      for (const auto& cc : trainingCategories()) paper |= c == cc.category;
      if (!paper) lines << tr("%1 %2 (new)").arg(QString::fromStdString(c)).arg(n);
    }
    perCategory_->setText(lines.join(", "));
  } catch (const Error& e) {
    showMessage(QString::fromStdString(e.what()), true);
  }
}

bool AnnotationWorkbench::eventFilter(QObject* watched, QEvent* event) {
  if (watched != view_->vtkView() || !doc_->isOpen()) return QWidget::eventFilter(watched, event);
  switch (event->type()) {
  case QEvent::MouseButtonPress:
  case QEvent::MouseMove:
  case QEvent::MouseButtonRelease: return viewMouse(event);
  case QEvent::Wheel: {
    auto* wh = static_cast<QWheelEvent*>(event);
    view_->setInteracting(true);
    wheelSettle_->start(); // every point again once the wheel rests
    view_->camera().halfHeight *= wh->angleDelta().y() > 0 ? 0.9f : 1.1f;
    view_->applyCamera();
    return true;
  }
  default: return QWidget::eventFilter(watched, event);
  }
}

// Returns whether the event stops here; the box widget's events go on to the view, which hands
// them to VTK.
bool AnnotationWorkbench::viewMouse(QEvent* event) {
  auto* m = static_cast<QMouseEvent*>(event);
  const QPoint at = m->position().toPoint();
  auto* w = view_->vtkView();
  if (event->type() == QEvent::MouseButtonPress) {
    pressAt_ = lastDrag_ = at;
    moved_ = false;
    view_->setInteracting(true);
    if (m->button() == Qt::LeftButton && brushMode_ != 0) {
      drag_ = Drag::Brush;
      doc_->brush(view_->camera(), w->size(), m->position(), radius_->value(), brushMode_ > 0);
      return true;
    }
    // The right button turns the view anywhere; the left one beside the box.
    const bool onBox = m->button() == Qt::LeftButton && view_->hitsBox(m->position());
    drag_ = onBox ? Drag::Box : m->button() == Qt::MiddleButton ? Drag::None : Drag::Orbit;
    return !onBox;
  }
  if (event->type() == QEvent::MouseMove) {
    moved_ = moved_ || (at - pressAt_).manhattanLength() > 3;
    switch (drag_) {
    case Drag::Brush:
      if (m->buttons() & Qt::LeftButton)
        doc_->brush(view_->camera(), w->size(), m->position(), radius_->value(), brushMode_ > 0);
      return true;
    case Drag::Orbit: orbit(at); return true;
    case Drag::Box: return !moved_; // a click's jitter does not turn the box
    case Drag::None: return true;
    }
    return true;
  }
  // Release.
  const Drag was = drag_;
  drag_ = Drag::None;
  view_->setInteracting(false);
  if (was != Drag::Box) return true;
  if (!moved_ && m->button() == Qt::LeftButton) {
    // A click on the box chooses the face under the cursor as the surface.
    const auto [origin, direction] = view_->camera().ray(m->position(), w->size());
    const int face = pickBoxFace(doc_->session().part().box, origin, direction);
    if (face >= 0 && face != doc_->session().face()) doc_->chooseFace(face);
  }
  return false; // the widget ends its interaction
}

void AnnotationWorkbench::orbit(const QPoint& to) {
  const QPoint d = to - lastDrag_;
  lastDrag_ = to;
  view_->camera().azimuth -= float(d.x()) * 0.01f;
  view_->camera().elevation = std::clamp(view_->camera().elevation + float(d.y()) * 0.01f, -1.5f, 1.5f);
  view_->applyCamera();
}

} // namespace adarpg::widgets
