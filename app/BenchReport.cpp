#include "app/BenchReport.h"

#include "core/common/Error.h"

#include <QDir>
#include <QGuiApplication>
#include <QImage>
#include <QPainter>
#include <QSaveFile>

#include <cstdio>
#include <sstream>

namespace adarpg::cli {
namespace {

// The paper (AdaRPG, ICCV 2025) reports an average success rate of 0.81 over its seven
// simulated tasks. Its per-task values could not be verified from a stored source, so the
// report shows only this average, labelled as the paper's.
constexpr double kPaperAverage = 0.81;
constexpr const char* kPaperLabel = "paper's reported average (7 tasks)";

std::string fmt(double v, const char* f = "%.2f") {
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string markdown(const BenchResult& r) {
  const auto table = summarize(r);
  std::ostringstream md;
  md << "# AdaRPG Console benchmark\n\n"
     << "Variant `" << r.settings.variant << "`, " << r.settings.episodes << " seeded episodes per task (seeds 0.."
     << r.settings.episodes - 1 << "), " << r.settings.repeats << " repeat group(s), " << r.workers
     << " worker processes. Wall " << fmt(r.wallS, "%.1f") << " s, worker CPU " << fmt(r.cpuS, "%.1f")
     << " s, peak memory per worker " << fmt(r.peakRssMbPerWorker, "%.0f") << " MB.\n\n"
     << "Backends (what ran each stage; stand-ins are named as such):\n\n";
  for (const auto& [k, v] : r.backends) md << "- " << k << ": `" << v << "`\n";
  md << "\n| task | episodes | success rate | std over repeats | median wall (s) | failures | paper |\n"
     << "|---|---|---|---|---|---|---|\n";
  int all = 0, succ = 0;
  for (const auto& [task, s] : table) {
    std::string failures;
    for (const auto& [reason, n] : s.failures)
      failures += (failures.empty() ? "" : "; ") + std::to_string(n) + " x " + reason;
    md << "| " << task << " | " << s.episodes << " | " << fmt(s.rate) << " | " << fmt(s.std) << " | "
       << fmt(s.medianWallS, "%.1f") << " | " << (failures.empty() ? "-" : failures) << " | n/a |\n";
    all += s.episodes;
    succ += s.successes;
  }
  md << "| **average** | " << all << " | " << fmt(all ? double(succ) / all : 0.0) << " |  |  |  | "
     << fmt(kPaperAverage) << " (" << kPaperLabel << ") |\n\n"
     << "The paper column holds only the average the paper reports over its own seven tasks; its per-task values "
        "are not reproduced. The two are not a like-for-like comparison: this build's task set, perception and "
        "reasoner (see the backends) differ from the paper's.\n";
  return md.str();
}

QImage chart(const BenchResult& r) {
  const auto table = summarize(r);
  const int n = int(table.size());
  const int left = 70, right = 30, top = 50, bottom = 90, barW = 56, gap = 28;
  const int plotW = std::max(300, n * (barW + gap) + gap), plotH = 320;
  QImage img(left + plotW + right, top + plotH + bottom, QImage::Format_RGB32);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(Qt::black);
  p.drawText(QRect(0, 8, img.width(), 30), Qt::AlignCenter,
             QString("Success rate per task, variant %1, %2 episodes each")
                 .arg(QString::fromStdString(r.settings.variant))
                 .arg(r.settings.episodes));
  auto yOf = [&](double v) { return top + plotH - int(v * plotH); };
  for (int k = 0; k <= 5; ++k) { // axis and grid
    const double v = k / 5.0;
    p.setPen(QColor(220, 220, 220));
    p.drawLine(left, yOf(v), left + plotW, yOf(v));
    p.setPen(Qt::black);
    p.drawText(QRect(0, yOf(v) - 8, left - 8, 16), Qt::AlignRight | Qt::AlignVCenter, QString::number(v, 'f', 1));
  }
  p.drawLine(left, top, left, top + plotH);
  p.drawLine(left, top + plotH, left + plotW, top + plotH);
  int x = left + gap;
  for (const auto& [task, s] : table) {
    const QRect bar(x, yOf(s.rate), barW, top + plotH - yOf(s.rate));
    p.fillRect(bar, QColor(70, 130, 180));
    if (s.std > 0) { // spread over repeats
      p.setPen(QPen(Qt::black, 2));
      const int cx = x + barW / 2;
      p.drawLine(cx, yOf(std::min(1.0, s.rate + s.std)), cx, yOf(std::max(0.0, s.rate - s.std)));
    }
    p.setPen(Qt::black);
    p.drawText(QRect(x - gap / 2, yOf(s.rate) - 18, barW + gap, 16), Qt::AlignCenter, QString::number(s.rate, 'f', 2));
    p.drawText(QRect(x - gap / 2, top + plotH + 6, barW + gap, 32), Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap,
               QString::fromStdString(task).replace('_', ' '));
    x += barW + gap;
  }
  p.setPen(QPen(QColor(200, 40, 40), 2, Qt::DashLine));
  p.drawLine(left, yOf(kPaperAverage), left + plotW, yOf(kPaperAverage));
  p.drawText(QRect(left, top + plotH + 44, plotW, 20), Qt::AlignCenter,
             QString("dashed: %1 %2").arg(kPaperLabel).arg(kPaperAverage, 0, 'f', 2));
  p.end();
  return img;
}

} // namespace

void writeBenchReport(const BenchResult& r, const QString& dirPath) {
  if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance()))
    throw Error("bench", "the report's chart needs a GUI application object (run through adarpg bench)");
  const QDir dir(dirPath);
  if (!QDir().mkpath(dir.path())) throw Error("bench", "cannot create folder " + dirPath.toStdString());
  QSaveFile md(dir.filePath("bench.md"));
  const QByteArray text = QByteArray::fromStdString(markdown(r));
  if (!md.open(QIODevice::WriteOnly) || md.write(text) != text.size() || !md.commit())
    throw Error("bench", "cannot write " + md.fileName().toStdString() + ": " + md.errorString().toStdString());
  QSaveFile png(dir.filePath("bench.png"));
  if (!png.open(QIODevice::WriteOnly) || !chart(r).save(&png, "PNG") || !png.commit())
    throw Error("bench", "cannot write " + png.fileName().toStdString() + ": " + png.errorString().toStdString());
}

} // namespace adarpg::cli
