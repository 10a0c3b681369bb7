#pragma once
/// An episode record as the panels show it, prepared on the thread that produced it (the
/// episode thread), so that the GUI thread neither copies the record nor converts its images:
/// the record itself, shared and immutable, beside the camera image, the colour-mapped depth
/// and the mask overlay as QImages (implicitly shared: showing them costs a reference count).
#include "widgets/views/DepthColouring.h"
#include "core/episode/Episode.h"

#include <QColor>
#include <QImage>
#include <QMetaType>

#include <memory>

namespace adarpg::widgets {

struct RecordView {
  std::shared_ptr<const EpisodeRecord> record; ///< never null in a view made by makeRecordView()
  QImage rgb;                                  ///< the frame's RGB image; null without a frame
  DepthColouring depth;                        ///< its depth, colour-mapped; image null without depth
  QImage maskOverlay;                          ///< the mask tinted in maskOverlayColour(); null without a mask
};
using SharedRecordView = std::shared_ptr<const RecordView>;

/// Makes the view of `record` (copied once, here). Images of `previous` whose source (frame or
/// mask) is unchanged are reused rather than converted again: most stages keep the frame.
SharedRecordView makeRecordView(const EpisodeRecord& record, const RecordView* previous = nullptr);
/// The view of a record that is already shared (no copy).
SharedRecordView makeRecordView(std::shared_ptr<const EpisodeRecord> record, const RecordView* previous = nullptr);

/// The colour (with alpha) the mask is tinted with over the image.
QColor maskOverlayColour();

} // namespace adarpg::widgets

Q_DECLARE_METATYPE(adarpg::widgets::SharedRecordView)
