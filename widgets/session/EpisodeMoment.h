#pragma once
/// The artifacts of an episode at one moment of its timeline: after a stage, or at one skill
/// call of the policy. The console shows them when a stage or a call is clicked, so that the
/// operator can look back at the image, mask and cloud that a step worked from.
#include "core/episode/Episode.h"

#include <QString>

namespace adarpg::widgets {

struct EpisodeMoment {
  /// The record as it stood then: later artifacts removed (after a stage), or the frame,
  /// boxes, mask, cloud, scores and grasp the call worked with (at a call).
  EpisodeRecord record;
  /// The part grounding a call worked on (index into the record's partGroundings); -1 for
  /// the episode's own capture, described part and cloud.
  int partGrounding = -1;
};

/// The record after stage `s` ran: what later stages produce (description, boxes, mask,
/// cloud, scores, code, skill calls, grasp, verdict) is taken out, in stage order.
EpisodeMoment momentAfterStage(const EpisodeRecord& record, Stage s);

/// The record at skill call `index` (0-based): its calls up to and including that one, the
/// grasp it had chosen by then, and, for a call after a named part was grounded mid-policy
/// (grasp_part("the door handle")), that grounding's frame, boxes, mask, cloud and scores.
/// Throws std::out_of_range for an index the record does not have.
EpisodeMoment momentAtCall(const EpisodeRecord& record, int index);

/// One line for the timeline: which call, its line, arguments and feedback, and where its
/// artifacts come from.
QString describeCall(const EpisodeRecord& record, const EpisodeMoment& moment, int index);

} // namespace adarpg::widgets
