#pragma once
/// Open object/URDF… of the Annotate workspace: a model (a URDF file such as PartNet-Mobility's
/// mobility.urdf with its meshes, a model folder, or an adarpg.json object file), its link tree
/// read off the GUI thread, the link to take as the part, and how to sample its surface (full
/// surface or one camera view, the number of points, the seed). Sample asks for it
/// (sampleRequested); a link without a mesh is refused here with a message.
#include "core/affordance/ModelLinkSource.h"

#include <QDialog>

#include <memory>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QTreeWidget;
class QTreeWidgetItem;

namespace adarpg::widgets {

class LinkPickerDialog : public QDialog {
  Q_OBJECT
public:
  LinkPickerDialog(ModelLinkSource source, QWidget* parent = nullptr);
  ~LinkPickerDialog() override;

  /// Reads the links of the model at `path` off the GUI thread; linksRead() once shown.
  void setModel(const QString& path);
  QString model() const;
  /// The selected link (empty when none).
  QString link() const;
  /// Selects `name` in the tree; false when the model has no such link.
  bool selectLink(const QString& name);
  LinkSurfaceOptions options() const;
  /// Sets the sampling: one camera view or the full surface, its points and seed.
  void setOptions(const LinkSurfaceOptions& options);
  QTreeWidget* linkTree() const { return tree_; }
  QPushButton* sampleButton() const { return sample_; }
  /// The dialog's last message (an error names the file or the link).
  QString messageText() const;
  /// The links are being read.
  bool reading() const { return reading_; }

Q_SIGNALS:
  /// The tree shows the model's links, or the message says why it cannot.
  void linksRead();
  void sampleRequested(const QString& model, const QString& link, const adarpg::LinkSurfaceOptions& options);

protected:
  void changeEvent(QEvent* event) override;

private:
  void showLinks(const std::vector<ModelLink>& links);
  void showMessage(const QString& text, bool error);
  void updateState();
  void retranslate();

  ModelLinkSource source_;
  QLineEdit* path_ = nullptr;
  QPushButton* chooseFile_ = nullptr;
  QPushButton* chooseFolder_ = nullptr;
  QTreeWidget* tree_ = nullptr;
  QComboBox* mode_ = nullptr;
  QSpinBox* points_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QLabel* modeLabel_ = nullptr;
  QLabel* pointsLabel_ = nullptr;
  QLabel* seedLabel_ = nullptr;
  QLabel* message_ = nullptr;
  QPushButton* sample_ = nullptr;
  QPushButton* close_ = nullptr;
  bool reading_ = false;
  bool messageIsError_ = false;
  int generation_ = 0; ///< of the latest read: an older read's answer is dropped
  QString readPath_;   ///< the model whose links the tree shows
};

} // namespace adarpg::widgets
