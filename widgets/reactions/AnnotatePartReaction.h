#pragma once
/// Annotate this part (the affordance view's button, Tools menu, Ctrl+Shift+A): the part cloud
/// the affordance view shows (with its normals and camera position), opened in the Annotate
/// workspace with its box fitted. Off, with a tool tip saying why, while there is no cloud yet.
#include "widgets/reactions/Reaction.h"

#include "core/episode/Episode.h"

#include <memory>

namespace adarpg::widgets {

class AnnotatePartReaction : public Reaction {
  Q_OBJECT
public:
  explicit AnnotatePartReaction(QWidget* dialogParent);

  /// The record whose part cloud the affordance view shows (null: none).
  void setRecord(std::shared_ptr<const EpisodeRecord> record);
  void retranslate() override;
  void updateState() override;

Q_SIGNALS:
  /// The operator asked to annotate `cloud`, named `what` ("episode:<task>:seed=<seed>").
  void annotateRequested(const adarpg::PartCloud& cloud, const QString& what);

protected:
  void act() override;
  bool mayAct() const override;

private:
  std::shared_ptr<const EpisodeRecord> record_;
};

} // namespace adarpg::widgets
