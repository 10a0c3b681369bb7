#pragma once
/// The main window's workspaces: Episode (every episode view a dock, the central widget an empty
/// strip) and
/// Annotate (the annotation workbench as the central widget, the log below it). Each keeps its
/// own dock layout: leaving one saves its QMainWindow state, entering one restores its own (or
/// lays out its default the first time). The toolbar's and the View menu's actions switch
/// (Ctrl+1, Ctrl+2); the current workspace and both layouts are stored in the settings.
#include <QByteArray>
#include <QObject>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

class QAction;
class QActionGroup;
class QDockWidget;
class QMainWindow;
class QSettings;
class QToolBar;
class QWidget;

namespace adarpg::widgets {

enum class Workspace { Episode, Annotate };

/// "episode" or "annotate", as --workspace and the settings spell them.
QString workspaceKey(Workspace w);
std::optional<Workspace> workspaceFromKey(const QString& key);

class WorkspaceSwitcher : public QObject {
  Q_OBJECT
public:
  /// What a workspace shows: its docks, its central widget (made on first entry; null for
  /// none) and its first layout (the docks already shown).
  struct Layout {
    std::vector<QDockWidget*> docks;
    std::function<QWidget*()> central;
    std::function<void()> firstLayout;
  };
  /// Starts in the episode workspace, whose layout `window` already has. `stateVersion`:
  /// saveState()'s version (a state of another version is not restored).
  WorkspaceSwitcher(QMainWindow& window, Layout episode, Layout annotate, int stateVersion);

  Workspace current() const { return current_; }
  void switchTo(Workspace w);
  /// The switch's toolbar (Episode | Annotate) and its actions.
  QToolBar* toolBar() const { return toolBar_; }
  QAction* action(Workspace w) const;

  /// The layouts and workspace stored in `s`: the episode layout at once, then the stored
  /// workspace (or `force`).
  void restore(const QSettings& s, std::optional<Workspace> force = std::nullopt);
  void save(QSettings& s);
  void retranslate();

Q_SIGNALS:
  void switched(adarpg::widgets::Workspace w);

private:
  const Layout& layout(Workspace w) const { return w == Workspace::Episode ? episode_ : annotate_; }
  QByteArray& state(Workspace w) { return w == Workspace::Episode ? episodeState_ : annotateState_; }
  void enter(Workspace w);

  QMainWindow& window_;
  Layout episode_, annotate_;
  int version_;
  Workspace current_ = Workspace::Episode;
  QByteArray episodeState_, annotateState_;
  QWidget* centre_ = nullptr; ///< the central widget: holds the workspace's own, or is an empty strip
  QToolBar* toolBar_ = nullptr;
  QActionGroup* group_ = nullptr;
  QAction* episodeAction_ = nullptr;
  QAction* annotateAction_ = nullptr;
};

} // namespace adarpg::widgets
