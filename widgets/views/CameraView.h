#pragma once
/// The captured frame, scaled to fit: its RGB image or its depth image (colour-mapped, with a
/// scale, pixels without depth drawn as a checkerboard), with the grounded boxes (phrase and
/// score) and the segmentation mask drawn over either. Plain QPainter, so it works on every
/// platform plugin.
/// The wheel zooms about the cursor, a right- or middle-button drag pans, a double click fits
/// the image again; a left-button drag draws a box that replaces the grounded one (boxDrawn).
/// The chosen box (the first: the one the segment stage uses) is drawn solid and labelled; the
/// other proposals faint, dashed and unlabelled, and only those that no box already drawn
/// covers by more than kProposalIou (non-maximum suppression), unless "Show all proposal boxes"
/// (showAllBoxesAction(), in the view's context menu: a right click without a drag) is on.
#include "widgets/views/DepthColouring.h"
#include "widgets/views/RecordView.h"
#include "core/episode/Episode.h"

#include <QImage>
#include <QPen>
#include <QWidget>

#include <memory>
#include <vector>

class QAction;

namespace adarpg::widgets {

class CameraView : public QWidget {
  Q_OBJECT
public:
  explicit CameraView(QWidget* parent = nullptr);

  /// Which image of the frame is drawn under the overlays.
  enum class Channel { Rgb, Depth };
  void setChannel(Channel channel);
  Channel channel() const { return channel_; }

  /// Shows the frame, boxes and mask of `record` (each may be absent), converting them here.
  void showRecord(const EpisodeRecord& record);
  /// Shows a prepared view: no conversion and no copy on this thread.
  void showView(const RecordView& view);
  void clear();

  bool hasImage() const { return !image_.isNull(); }
  bool hasDepth() const { return !depth_.image.isNull(); }
  /// The colour-mapped depth of the shown frame (its image is null without depth).
  const DepthColouring& depth() const { return depth_; }
  /// The depth under image pixel `p` in metres: NaN where the frame has no reading there.
  float depthAt(const QPointF& imagePixel) const;
  bool hasMask() const { return !maskOverlay_.isNull(); }
  int boxCount() const { return static_cast<int>(boxes_.size()); }
  /// "phrase score" as drawn on box `i`.
  QString boxLabel(int i) const;

  /// Proposals overlapping a box drawn before them by more than this IoU are not drawn.
  static constexpr double kProposalIou = 0.5;
  /// A box as the overlay draws it: its index among the record's boxes, whether it is the
  /// chosen one, whether its label is drawn, and the pen of its outline.
  struct DrawnBox {
    int index = 0;
    bool chosen = false;
    bool labelled = false;
    QPen pen;
  };
  /// The boxes drawn now, in drawing order (the chosen one first).
  std::vector<DrawnBox> drawnBoxes() const;
  /// Checkable: draw every proposal, each labelled, instead of the suppressed set.
  QAction* showAllBoxesAction() const { return showAll_; }

  /// Zoom factor over the fitted image (1 = fit) and the pan offset in widget pixels.
  double zoom() const { return zoom_; }
  QPointF pan() const { return pan_; }
  void setZoom(double zoom, const QPointF& about);
  /// Back to the fitted, centred image.
  void resetView();
  /// The image pixel under widget position `p` (may lie outside the image).
  QPointF toImage(const QPointF& p) const;

  /// Where the image is drawn, in this widget's coordinates (empty without an image).
  QRectF imageRect() const;
  /// The colour (with alpha) the mask is tinted with over the image.
  static QColor maskColour();

  QSize sizeHint() const override { return {640, 480}; }
  QSize minimumSizeHint() const override { return {160, 120}; }

Q_SIGNALS:
  void channelChanged(adarpg::widgets::CameraView::Channel channel);
  /// The operator drew `box` (image pixels, clipped to the image, phrase "operator").
  void boxDrawn(const adarpg::Box& box);

protected:
  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  void changeEvent(QEvent* event) override;

private:
  QRectF fittedRect() const;
  void drawBoxes(QPainter& p, const QRectF& target) const;
  void drawDepthScale(QPainter& p) const;
  void popUpMenu(const QPoint& globalPos);
  void retranslate();

  double zoom_ = 1.0;
  QPointF pan_;
  enum class Drag { None, Box, Pan } drag_ = Drag::None;
  QPointF dragStart_, dragNow_; ///< widget coordinates

  Channel channel_ = Channel::Rgb;
  QImage image_;
  DepthColouring depth_;
  std::shared_ptr<const EpisodeRecord> record_; ///< the shown record: its depth, for depthAt()
  QImage maskOverlay_;
  std::vector<Box> boxes_;
  QAction* showAll_ = nullptr;
};

} // namespace adarpg::widgets
