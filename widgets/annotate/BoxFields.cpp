#include "widgets/annotate/BoxFields.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>

#include <cmath>

namespace adarpg::widgets {
namespace {

Eigen::Vector3f& rowOf(BoxPlacement& p, int row) { return row == 0 ? p.centre : row == 1 ? p.size : p.yawPitchRollDeg; }

/// Centre and sides are typed in millimetres, the turn in degrees.
double unitOf(int row) { return row < 2 ? 1000.0 : 1.0; }

} // namespace

BoxFields::BoxFields(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("boxFields"));
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  const QString rows[3] = {tr("Centre (mm)"), tr("Sides (mm)"), tr("Yaw, pitch, roll (°)")};
  const char* names[3] = {"boxCentre", "boxSides", "boxTurn"};
  for (int r = 0; r < 3; ++r) {
    grid->addWidget(new QLabel(rows[r], this), r, 0);
    for (int c = 0; c < 3; ++c) {
      auto* f = new QDoubleSpinBox(this);
      f->setObjectName(QString::fromLatin1(names[r]) + QString::number(c));
      f->setDecimals(1);
      f->setKeyboardTracking(false); // a value counts when it is entered, not per digit
      if (r == 0)
        f->setRange(-1e5, 1e5);
      else if (r == 1)
        f->setRange(0.1, 1e4);
      else
        f->setRange(-180, 180);
      f->setSingleStep(r == 2 ? 5 : 1);
      connect(f, &QDoubleSpinBox::valueChanged, this, [this, r, c] { take(r, c); });
      fields_[r][c] = f;
      grid->addWidget(f, r, c + 1);
    }
  }
  setEnabled(false);
}

double BoxFields::shown(const BoxPlacement& p, int row, int column) {
  BoxPlacement copy = p;
  return std::round(double(rowOf(copy, row)[column]) * unitOf(row) * 10.0) / 10.0;
}

void BoxFields::setBox(const PartBox& box) {
  placement_ = placementOf(box);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const QSignalBlocker block(fields_[r][c]);
      fields_[r][c]->setValue(shown(placement_, r, c));
    }
  setEnabled(true);
}

void BoxFields::take(int row, int column) {
  const double v = fields_[row][column]->value();
  if (std::abs(v - shown(placement_, row, column)) < 1e-9) return; // what is shown already
  rowOf(placement_, row)[column] = float(v / unitOf(row));
  Q_EMIT edited(boxOfPlacement(placement_));
}

} // namespace adarpg::widgets
