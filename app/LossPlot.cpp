#include "app/LossPlot.h"
#include "core/common/Error.h"

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QSaveFile>

#include <algorithm>

namespace adarpg::cli {

void writeLossPlot(const QString& path, const std::vector<float>& stepLoss, const std::vector<float>& epochLoss,
                   const QString& title) {
  const int left = 70, right = 20, top = 40, bottom = 50, W = 720, H = 360;
  QImage img(left + W + right, top + H + bottom, QImage::Format_RGB32);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  float hi = 0;
  for (float v : stepLoss) hi = std::max(hi, v);
  if (hi <= 0) hi = 1;
  const std::size_t n = std::max<std::size_t>(stepLoss.size(), 2);
  auto X = [&](double step) { return left + W * step / double(n - 1); };
  auto Y = [&](double v) { return top + H * (1.0 - v / hi); };
  p.setPen(QPen(Qt::black, 1));
  p.drawRect(left, top, W, H);
  for (int k = 0; k <= 4; ++k) {
    const double v = hi * k / 4;
    p.drawText(QRectF(0, Y(v) - 8, left - 6, 16), Qt::AlignRight | Qt::AlignVCenter, QString::number(v, 'f', 3));
  }
  p.drawText(QRectF(left, top + H + 8, W, 20), Qt::AlignCenter,
             QString("optimiser step (%1 in all)").arg(stepLoss.size()));
  p.drawText(QRectF(left, 8, W, 24), Qt::AlignCenter, title);
  p.setPen(QPen(QColor(150, 180, 230), 1));
  for (std::size_t i = 1; i < stepLoss.size(); ++i)
    p.drawLine(QPointF(X(i - 1), Y(stepLoss[i - 1])), QPointF(X(i), Y(stepLoss[i])));
  p.setPen(QPen(QColor(20, 50, 140), 2));
  const double per = epochLoss.empty() ? 0 : double(stepLoss.size()) / double(epochLoss.size());
  for (std::size_t e = 1; e < epochLoss.size(); ++e)
    p.drawLine(QPointF(X(per * (e - 0.5)), Y(epochLoss[e - 1])), QPointF(X(per * (e + 0.5)), Y(epochLoss[e])));
  p.end();
  QByteArray png;
  QBuffer buf(&png);
  buf.open(QIODevice::WriteOnly);
  img.save(&buf, "PNG");
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(png) != png.size() || !f.commit())
    throw Error("train", "cannot write the loss plot '" + path.toStdString() + "'");
}

} // namespace adarpg::cli
