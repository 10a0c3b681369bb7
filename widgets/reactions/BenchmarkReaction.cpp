#include "widgets/reactions/BenchmarkReaction.h"

#include "widgets/panels/BenchmarkPanel.h"

#include <QAction>
#include <QDialog>
#include <QFileDialog>
#include <QVBoxLayout>

namespace adarpg::widgets {

BenchmarkReaction::BenchmarkReaction(QWidget* dialogParent)
    : Reaction("actionOpenBenchmark", QKeySequence(Qt::CTRL | Qt::Key_B), dialogParent, nullptr) {
  retranslate();
}

void BenchmarkReaction::act() {
  const QString path = QFileDialog::getOpenFileName(dialogParent(), tr("Open benchmark result"), QString(),
                                                    tr("Benchmark results (*.json);;All files (*)"));
  if (!path.isEmpty()) openResult(path);
}

bool BenchmarkReaction::openResult(const QString& path) {
  if (!window_) {
    window_ = new QDialog(dialogParent());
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

void BenchmarkReaction::retranslate() { action()->setText(tr("Open &benchmark result…")); }

} // namespace adarpg::widgets
