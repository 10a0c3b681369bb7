#pragma once
/// The annotation workbench: open a part cloud, fit or adjust its bounding box, choose the
/// affordance surface, correct labels with the brush, save it into a part set, and browse
/// that set. Every step goes through AnnotationDocument (undo/redo); the labels are redrawn
/// after each.
#include <QWidget>

class QAction;
class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;
class QTimer;
class QTreeWidget;

namespace adarpg {
struct PartCloud;
}

namespace adarpg::widgets {

class AnnotationDocument;
class AnnotationView;
class BoxFields;
class RetrainCompare;

class AnnotationWorkbench : public QWidget {
  Q_OBJECT
public:
  explicit AnnotationWorkbench(QWidget* parent = nullptr);
  ~AnnotationWorkbench() override;

  AnnotationDocument* document() const { return doc_; }
  AnnotationView* view() const { return view_; }

  /// The workbench's actions by object name: "open", "openPart", "fit", "face+x" ... "face-z",
  /// "brushOn", "brushOff", "undo", "redo", "save", "retrain".
  QAction* action(const QString& name) const;

  /// Opens a cloud the console already has (the episode's part cloud).
  void openCloud(const PartCloud& cloud, const QString& what);
  /// Shows the part set `dir` in the browser and makes it the save target.
  void setDatasetFolder(const QString& dir);

  QLineEdit* categoryEdit() const;
  QLineEdit* kindEdit() const { return kind_; }
  QSpinBox* brushRadius() const { return radius_; }
  /// "positives N, negatives M" as the panel shows it.
  QString countsText() const;
  /// The last message of the panel (an error names the file or field).
  QString messageText() const;
  QTreeWidget* datasetTree() const { return tree_; }
  /// The box as typed numbers (centre, sides, turn).
  BoxFields* boxFields() const { return boxFields_; }
  /// Retrain on the part set and compare with the weights in use (the "retrain" action).
  RetrainCompare* retraining() const { return retrain_; }
  /// Shows `text` in the panel (red when `error`).
  void showMessage(const QString& text, bool error);

Q_SIGNALS:
  /// "Use for next episode" in the comparison: `weights` are stored as the part affordance
  /// weights; the console makes its backends with them (SettingsReaction::applyAffordanceWeights).
  void affordanceWeightsChosen(const QString& weights);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void refresh();
  void refreshDataset();
  void applyTarget();
  void opened();
  bool viewMouse(QEvent* event);
  void orbit(const QPoint& to);

  AnnotationDocument* doc_ = nullptr;
  AnnotationView* view_ = nullptr;
  QComboBox* category_ = nullptr;
  QLineEdit* kind_ = nullptr;
  QLineEdit* folder_ = nullptr;
  QLineEdit* filter_ = nullptr;
  QComboBox* face_ = nullptr;
  QSpinBox* radius_ = nullptr;
  QLabel* counts_ = nullptr;
  QLabel* message_ = nullptr;
  QLabel* perCategory_ = nullptr;
  QTreeWidget* tree_ = nullptr;
  BoxFields* boxFields_ = nullptr;
  RetrainCompare* retrain_ = nullptr;
  int brushMode_ = 0; ///< 1 on, -1 off, 0 no brush (the mouse turns the view)
  /// What the mouse button held in the view does: the brush, turning the view, or the box
  /// widget (a handle or a face of the box was pressed; a click without motion picks the face).
  enum class Drag { None, Brush, Orbit, Box } drag_ = Drag::None;
  QPoint pressAt_, lastDrag_;
  bool moved_ = false;
  QTimer* wheelSettle_ = nullptr;
};

} // namespace adarpg::widgets
