#include "widgets/annotate/AnnotationDocument.h"
#include "widgets/annotate/AnnotationCamera.h"

#include "core/affordance/BoxFit.h"
#include "core/affordance/BoxGeometry.h"
#include "core/affordance/CloudFile.h"
#include "core/affordance/DatasetFolder.h"
#include "core/affordance/PartDataset.h"
#include "core/common/Error.h"

#include <QDir>
#include <QUndoCommand>

namespace adarpg::widgets {

/// One step on the undo stack: the edit, and the edit that undoes it (filled when it runs).
class AnnotationEditCommand : public QUndoCommand {
public:
  AnnotationEditCommand(AnnotationDocument* doc, AnnotationEdit edit, const QString& text)
      : QUndoCommand(text), doc_(doc), edit_(std::move(edit)) {}
  void redo() override {
    doc_->endPreview();
    undo_ = doc_->applyNow(edit_);
  }
  void undo() override {
    doc_->endPreview();
    doc_->applyNow(undo_);
  }

private:
  AnnotationDocument* doc_;
  AnnotationEdit edit_, undo_;
};

AnnotationDocument::AnnotationDocument(QObject* parent) : QObject(parent) {}
AnnotationDocument::~AnnotationDocument() = default;

bool AnnotationDocument::openCloud(const PartCloud& cloud, const QString& what, const QString& source) {
  LabelledPart part;
  part.cloud = cloud;
  part.source = source.isEmpty() ? "annotated:" + what.toStdString() : source.toStdString();
  try {
    auto s = std::make_unique<AnnotationSession>(std::move(part), what.toStdString());
    what_ = what;
    replacing_.clear();
    return adopt(std::move(s));
  } catch (const Error& e) {
    Q_EMIT failed(QString::fromStdString(e.what()));
    return false;
  }
}

bool AnnotationDocument::openCloudFile(const QString& path) {
  try {
    return openCloud(readCloudFile(path.toStdString()), path);
  } catch (const Error& e) {
    Q_EMIT failed(QString::fromStdString(e.what()));
    return false;
  }
}

bool AnnotationDocument::openDatasetPart(const QString& dir, const QString& json) {
  const QString path = QDir(dir).filePath(json);
  try {
    LabelledPart part = loadPart(path.toStdString());
    const QString category = QString::fromStdString(part.category), kind = QString::fromStdString(part.kind);
    auto s = std::make_unique<AnnotationSession>(std::move(part), path.toStdString());
    what_ = path;
    dir_ = dir;
    category_ = category;
    kind_ = kind;
    replacing_ = json;
    return adopt(std::move(s));
  } catch (const Error& e) {
    Q_EMIT failed(QString::fromStdString(e.what()));
    return false;
  }
}

bool AnnotationDocument::adopt(std::unique_ptr<AnnotationSession> session) {
  previewing_ = false;
  undo_.clear();
  session_ = std::move(session);
  Q_EMIT opened();
  Q_EMIT changed();
  return true;
}

AnnotationEdit AnnotationDocument::applyNow(const AnnotationEdit& edit) {
  AnnotationEdit undo = session_->apply(edit);
  Q_EMIT changed();
  return undo;
}

void AnnotationDocument::applyEdit(const AnnotationEdit& edit, const QString& text) {
  if (!session_) return;
  endPreview();
  undo_.push(new AnnotationEditCommand(this, edit, text));
}

void AnnotationDocument::fitBox() {
  if (!session_) return;
  endPreview();
  const PartBox box = fitOrientedBox(session_->part().cloud);
  const int face = session_->face() >= 0 ? session_->face() : 5;
  applyEdit(AnnotationEdit::onFace(box, face), tr("Fit box"));
}

void AnnotationDocument::chooseFace(int face) {
  if (!session_ || face < 0 || face >= kBoxFaces) return;
  endPreview();
  applyEdit(AnnotationEdit::onFace(session_->part().box, face),
            tr("Surface on face %1").arg(QString::fromStdString(boxFaceName(face))));
}

void AnnotationDocument::placePlane(const SurfacePlane& plane) {
  if (!session_) return;
  endPreview();
  applyEdit(AnnotationEdit::onPlane(session_->part().box, plane), tr("Place surface plane"));
}

AnnotationEdit AnnotationDocument::boxEdit(const PartBox& box) const {
  return session_->face() >= 0 ? AnnotationEdit::onFace(box, session_->face())
                               : AnnotationEdit::onPlane(box, session_->part().surface);
}

void AnnotationDocument::setBox(const PartBox& box) {
  if (!session_) return;
  endPreview();
  if (sameBox(box, session_->part().box, 1e-6f)) {
    Q_EMIT changed(); // a drag that came back where it started: nothing to undo
    return;
  }
  applyEdit(boxEdit(box), tr("Move box"));
}

void AnnotationDocument::previewBox(const PartBox& box) {
  if (!session_) return;
  const AnnotationEdit undo = session_->apply(boxEdit(box));
  if (!previewing_) beforePreview_ = undo; // later steps of the same drag undo to the first one's start
  previewing_ = true;
  Q_EMIT changed();
}

void AnnotationDocument::endPreview() {
  if (!previewing_) return;
  previewing_ = false;
  session_->apply(beforePreview_);
}

int AnnotationDocument::brush(const AnnotationCamera& camera, const QSize& size, const QPointF& centre, double radius,
                              bool add) {
  if (!session_) return 0;
  endPreview();
  const auto& part = session_->part();
  std::vector<std::uint32_t> hit;
  const double r2 = radius * radius;
  // AnnotationCamera::project() with its axes worked out once, not per point.
  const Eigen::Vector3f right = camera.right(), up = camera.up();
  const float scale = float(size.height()) / (2 * camera.halfHeight);
  const double cx = size.width() / 2.0 - centre.x(), cy = size.height() / 2.0 - centre.y();
  for (std::size_t i = 0; i < part.cloud.size(); ++i) {
    const Eigen::Vector3f d = part.cloud.points[i] - camera.focal;
    const double dx = cx + double(d.dot(right) * scale), dy = cy - double(d.dot(up) * scale);
    // Only the points whose label would change count as a step.
    if (dx * dx + dy * dy <= r2 && (part.labels[i] != 0) != add) hit.push_back(std::uint32_t(i));
  }
  if (hit.empty()) return 0;
  const int n = int(hit.size());
  applyEdit(AnnotationEdit::brush(std::move(hit), add ? 1 : -1), add ? tr("Brush on") : tr("Brush off"));
  return n;
}

void AnnotationDocument::setTarget(const QString& dir, const QString& category, const QString& kind) {
  if (dir != dir_) replacing_.clear(); // a corrected part goes back to its own set only
  dir_ = dir;
  category_ = category.trimmed();
  kind_ = kind.trimmed();
}

QString AnnotationDocument::save() {
  if (!session_) return {};
  try {
    if (dir_.isEmpty()) throw Error("annotate", "choose a part set folder to save into");
    const LabelledPart part = session_->annotatedPart(category_.toStdString(), kind_.toStdString());
    QString name = replacing_;
    if (name.isEmpty())
      name = QString::fromStdString(appendPart(dir_.toStdString(), part));
    else
      replacePart(dir_.toStdString(), name.toStdString(), part);
    replacing_ = name;
    undo_.setClean();
    const QString path = QDir(dir_).filePath(name);
    Q_EMIT saved(path);
    return path;
  } catch (const Error& e) {
    Q_EMIT failed(QString::fromStdString(e.what()));
    return {};
  }
}

} // namespace adarpg::widgets
