#include "widgets/annotate/LinkPickerDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <QtConcurrent>

#include <limits>
#include <map>

namespace adarpg::widgets {
namespace {

struct LinksRead {
  std::vector<ModelLink> links;
  QString error;
};

constexpr int kMeshesRole = Qt::UserRole + 1;

} // namespace

LinkPickerDialog::LinkPickerDialog(ModelLinkSource source, QWidget* parent)
    : QDialog(parent), source_(std::move(source)) {
  setObjectName(QStringLiteral("linkPickerDialog"));
  path_ = new QLineEdit(this);
  path_->setObjectName(QStringLiteral("linkModelPath"));
  chooseFile_ = new QPushButton(this);
  chooseFolder_ = new QPushButton(this);
  auto* pathRow = new QHBoxLayout;
  pathRow->addWidget(path_, 1);
  pathRow->addWidget(chooseFile_);
  pathRow->addWidget(chooseFolder_);

  tree_ = new QTreeWidget(this);
  tree_->setObjectName(QStringLiteral("linkTree"));
  tree_->setColumnCount(2);
  tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  tree_->header()->setStretchLastSection(false);

  mode_ = new QComboBox(this);
  mode_->setObjectName(QStringLiteral("linkViewMode"));
  mode_->addItems({QString(), QString()});
  points_ = new QSpinBox(this);
  points_->setObjectName(QStringLiteral("linkPoints"));
  points_->setRange(1000, 200000);
  points_->setSingleStep(1000);
  points_->setValue(6000);
  seed_ = new QSpinBox(this);
  seed_->setObjectName(QStringLiteral("linkSeed"));
  seed_->setRange(0, std::numeric_limits<int>::max());
  seed_->setValue(1);
  modeLabel_ = new QLabel(this);
  pointsLabel_ = new QLabel(this);
  seedLabel_ = new QLabel(this);
  auto* form = new QFormLayout;
  form->addRow(modeLabel_, mode_);
  form->addRow(pointsLabel_, points_);
  form->addRow(seedLabel_, seed_);

  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("linkMessage"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* buttons = new QDialogButtonBox(this);
  sample_ = buttons->addButton(QString(), QDialogButtonBox::AcceptRole);
  sample_->setObjectName(QStringLiteral("sampleLinkButton"));
  sample_->setDefault(true);
  close_ = buttons->addButton(QDialogButtonBox::Close);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(pathRow);
  layout->addWidget(tree_, 1);
  layout->addLayout(form);
  layout->addWidget(message_);
  layout->addWidget(buttons);
  resize(560, 520);

  connect(path_, &QLineEdit::editingFinished, this, [this] {
    if (path_->text() != readPath_) setModel(path_->text());
  });
  connect(chooseFile_, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Open object or URDF"), path_->text(),
                                                   tr("Models (*.urdf *.json);;All files (*)"));
    if (!f.isEmpty()) setModel(f);
  });
  connect(chooseFolder_, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Model folder"), path_->text());
    if (!d.isEmpty()) setModel(d);
  });
  connect(tree_, &QTreeWidget::currentItemChanged, this, &LinkPickerDialog::updateState);
  connect(tree_, &QTreeWidget::itemActivated, this, [this] {
    if (sample_->isEnabled()) sample_->click();
  });
  connect(mode_, &QComboBox::currentIndexChanged, this, &LinkPickerDialog::updateState);
  connect(sample_, &QPushButton::clicked, this, [this] {
    if (!sample_->isEnabled() || link().isEmpty()) return;
    Q_EMIT sampleRequested(readPath_, link(), options());
    accept();
  });
  connect(close_, &QPushButton::clicked, this, &QDialog::reject);
  retranslate();
  updateState();
}

LinkPickerDialog::~LinkPickerDialog() = default;

void LinkPickerDialog::retranslate() {
  setWindowTitle(tr("Open object or URDF"));
  path_->setPlaceholderText(tr("mobility.urdf, a model folder, or an adarpg.json object file"));
  chooseFile_->setText(tr("File…"));
  chooseFolder_->setText(tr("Folder…"));
  tree_->setHeaderLabels({tr("Link"), tr("Meshes")});
  mode_->setItemText(0, tr("Full surface (exact normals)"));
  mode_->setItemText(1, tr("One camera view (normals estimated)"));
  modeLabel_->setText(tr("Sampling"));
  pointsLabel_->setText(tr("Points"));
  points_->setToolTip(tr("Samples of the full surface; one view keeps what its camera sees"));
  seedLabel_->setText(tr("Seed"));
  seed_->setToolTip(tr("Seed of the samples, of the view's camera and of an object file's parameters"));
  sample_->setText(tr("Sample and open"));
}

void LinkPickerDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QDialog::changeEvent(event);
}

void LinkPickerDialog::setModel(const QString& path) {
  path_->setText(path);
  readPath_ = path;
  tree_->clear();
  const int generation = ++generation_;
  if (path.trimmed().isEmpty() || !source_) {
    showMessage(source_ ? tr("Choose a model first.") : tr("This console cannot read models."), !source_);
    return updateState();
  }
  reading_ = true;
  showMessage(tr("Reading the links of %1…").arg(path), false);
  updateState();
  auto* watcher = new QFutureWatcher<LinksRead>(this);
  connect(watcher, &QFutureWatcher<LinksRead>::finished, this, [this, watcher, generation] {
    watcher->deleteLater();
    if (generation != generation_) return; // another model was chosen meanwhile
    reading_ = false;
    const LinksRead r = watcher->result();
    if (!r.error.isEmpty())
      showMessage(r.error, true);
    else
      showLinks(r.links);
    updateState();
    Q_EMIT linksRead();
  });
  const std::uint64_t seed = static_cast<std::uint64_t>(seed_->value());
  watcher->setFuture(QtConcurrent::run([links = source_.links, p = path.toStdString(), seed] {
    LinksRead r;
    try {
      r.links = links(p, seed);
    } catch (const std::exception& e) {
      r.error = QString::fromStdString(e.what());
    }
    return r;
  }));
}

void LinkPickerDialog::showLinks(const std::vector<ModelLink>& links) {
  std::map<std::string, QTreeWidgetItem*> items;
  int withMesh = 0;
  QTreeWidgetItem* first = nullptr;
  for (const ModelLink& l : links) {
    const auto parent = items.find(l.parent);
    auto* it = parent == items.end() ? new QTreeWidgetItem(tree_) : new QTreeWidgetItem(parent->second);
    it->setText(0, QString::fromStdString(l.name));
    it->setText(1, l.meshes > 0 ? QString::number(l.meshes) : tr("no mesh"));
    it->setData(0, kMeshesRole, l.meshes);
    if (l.meshes == 0) {
      it->setForeground(0, palette().brush(QPalette::Disabled, QPalette::Text));
      it->setForeground(1, palette().brush(QPalette::Disabled, QPalette::Text));
      it->setToolTip(0, tr("This link has no mesh to sample"));
    } else if (!first) {
      first = it;
    }
    withMesh += l.meshes > 0;
    items[l.name] = it;
  }
  tree_->expandAll();
  if (first) tree_->setCurrentItem(first);
  showMessage(withMesh > 0 ? tr("%1 links, %2 with a mesh. Pick the part's link.").arg(links.size()).arg(withMesh)
                           : tr("No link of %1 has a mesh to sample.").arg(readPath_),
              withMesh == 0);
}

QString LinkPickerDialog::model() const { return readPath_; }

QString LinkPickerDialog::link() const {
  const QTreeWidgetItem* it = tree_->currentItem();
  return it ? it->text(0) : QString();
}

bool LinkPickerDialog::selectLink(const QString& name) {
  const auto found = tree_->findItems(name, Qt::MatchExactly | Qt::MatchRecursive, 0);
  if (found.isEmpty()) return false;
  tree_->setCurrentItem(found.front());
  return true;
}

LinkSurfaceOptions LinkPickerDialog::options() const {
  LinkSurfaceOptions o;
  o.singleView = mode_->currentIndex() == 1;
  o.points = static_cast<std::size_t>(points_->value());
  o.seed = static_cast<std::uint64_t>(seed_->value());
  return o;
}

void LinkPickerDialog::setOptions(const LinkSurfaceOptions& o) {
  mode_->setCurrentIndex(o.singleView ? 1 : 0);
  points_->setValue(static_cast<int>(o.points));
  seed_->setValue(static_cast<int>(o.seed));
}

QString LinkPickerDialog::messageText() const { return message_->text(); }

void LinkPickerDialog::showMessage(const QString& text, bool error) {
  message_->setText(text);
  messageIsError_ = error;
  message_->setStyleSheet(error ? QStringLiteral("color: #d04040;") : QString());
}

void LinkPickerDialog::updateState() {
  const QTreeWidgetItem* it = tree_->currentItem();
  const bool hasMesh = it && it->data(0, kMeshesRole).toInt() > 0;
  sample_->setEnabled(!reading_ && hasMesh);
  points_->setEnabled(mode_->currentIndex() == 0);
  if (it && !hasMesh && !reading_)
    showMessage(tr("Link '%1' has no mesh to sample: pick a link with a mesh (the Meshes column).").arg(it->text(0)),
                true);
  else if (hasMesh && messageIsError_)
    showMessage(tr("Link '%1': %2 mesh(es).").arg(it->text(0)).arg(it->data(0, kMeshesRole).toInt()), false);
}

} // namespace adarpg::widgets
