#pragma once
/// The captured RGB frame, scaled to fit, with the grounded boxes (phrase and score) and the
/// segmentation mask drawn over it. Plain QPainter, so it works on every platform plugin.
#include "episode/Episode.h"

#include <QImage>
#include <QWidget>

#include <vector>

namespace adarpg::widgets {

class CameraView : public QWidget {
  Q_OBJECT
public:
  explicit CameraView(QWidget* parent = nullptr);

  /// Shows the frame, boxes and mask of `record` (each may be absent).
  void showRecord(const EpisodeRecord& record);
  void clear();

  bool hasImage() const { return !image_.isNull(); }
  bool hasMask() const { return !maskOverlay_.isNull(); }
  int boxCount() const { return static_cast<int>(boxes_.size()); }
  /// "phrase score" as drawn on box `i`.
  QString boxLabel(int i) const;

  QSize sizeHint() const override { return {640, 480}; }
  QSize minimumSizeHint() const override { return {160, 120}; }

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  QRectF imageRect() const;

  QImage image_;
  QImage maskOverlay_;
  std::vector<Box> boxes_;
};

} // namespace adarpg::widgets
