#include "reactions/BenchmarkReaction.h"

#include "panels/BenchmarkPanel.h"

#include <QAction>
#include <QDialog>
#include <QFileDialog>
#include <QVBoxLayout>

namespace adarpg::widgets {

BenchmarkReaction::BenchmarkReaction(QWidget* dialogParent) : QObject(dialogParent), dialogParent_(dialogParent) {
  action_ = new QAction(this);
  action_->setObjectName(QStringLiteral("actionOpenBenchmark"));
  action_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_B));
  connect(action_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getOpenFileName(dialogParent_, tr("Open benchmark result"), QString(),
                                                      tr("Benchmark results (*.json);;All files (*)"));
    if (!path.isEmpty()) openResult(path);
  });
  retranslate();
}

bool BenchmarkReaction::openResult(const QString& path) {
  if (!window_) {
    window_ = new QDialog(dialogParent_);
    window_->setObjectName(QStringLiteral("benchmarkWindow"));
    window_->setModal(false);
    window_->resize(760, 560);
    panel_ = new BenchmarkPanel(window_);
    auto* layout = new QVBoxLayout(window_);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(panel_);
  }
  QString error;
  if (!panel_->load(path, &error)) {
    Q_EMIT errorOccurred(QStringLiteral("benchmark"), error);
    return false;
  }
  window_->setWindowTitle(tr("Benchmark: %1").arg(path));
  window_->show();
  window_->raise();
  return true;
}

void BenchmarkReaction::retranslate() { action_->setText(tr("Open &benchmark result…")); }

} // namespace adarpg::widgets
