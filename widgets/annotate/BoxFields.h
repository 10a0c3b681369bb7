#pragma once
/// The part box typed as numbers: its centre and sides in millimetres and its turn as yaw,
/// pitch and roll in degrees (BoxPlacement). Shows the box it is given without a signal; a
/// value the operator changes becomes one edited() box, the other values kept exactly as
/// they were (not as rounded for display).
#include "core/affordance/BoxGeometry.h"

#include <QWidget>

class QDoubleSpinBox;

namespace adarpg::widgets {

class BoxFields : public QWidget {
  Q_OBJECT
public:
  explicit BoxFields(QWidget* parent = nullptr);

  /// Shows `box` (no edited() signal).
  void setBox(const PartBox& box);
  /// Row 0 centre, 1 sides, 2 turn; column 0-2 x y z (yaw pitch roll for the turn).
  QDoubleSpinBox* field(int row, int column) const { return fields_[row][column]; }

Q_SIGNALS:
  /// The box with the value the operator typed.
  void edited(const adarpg::PartBox& box);

private:
  void take(int row, int column);
  static double shown(const BoxPlacement& p, int row, int column);

  BoxPlacement placement_;
  QDoubleSpinBox* fields_[3][3] = {};
};

} // namespace adarpg::widgets
