#include "widgets/window/Workspaces.h"

#include "widgets/session/SettingsKeys.h"

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QMainWindow>
#include <QSettings>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>

namespace adarpg::widgets {

QString workspaceKey(Workspace w) {
  return w == Workspace::Annotate ? QStringLiteral("annotate") : QStringLiteral("episode");
}

std::optional<Workspace> workspaceFromKey(const QString& key) {
  if (key == QLatin1String("episode")) return Workspace::Episode;
  if (key == QLatin1String("annotate")) return Workspace::Annotate;
  return std::nullopt;
}

WorkspaceSwitcher::WorkspaceSwitcher(QMainWindow& window, Layout episode, Layout annotate, int stateVersion)
    : QObject(&window), window_(window), episode_(std::move(episode)), annotate_(std::move(annotate)),
      version_(stateVersion) {
  toolBar_ = new QToolBar(&window);
  toolBar_->setObjectName(QStringLiteral("workspaceToolBar")); // saveState() restores toolbars by name
  toolBar_->setToolButtonStyle(Qt::ToolButtonTextOnly);
  group_ = new QActionGroup(this);
  const auto add = [this](const char* name, Qt::Key key, Workspace w) {
    QAction* a = toolBar_->addAction(QString());
    a->setObjectName(QString::fromLatin1(name));
    a->setCheckable(true);
    a->setShortcut(QKeySequence(Qt::CTRL | key));
    group_->addAction(a);
    connect(a, &QAction::triggered, this, [this, w] { switchTo(w); });
    return a;
  };
  episodeAction_ = add("actionEpisodeWorkspace", Qt::Key_1, Workspace::Episode);
  annotateAction_ = add("actionAnnotateWorkspace", Qt::Key_2, Workspace::Annotate);
  episodeAction_->setChecked(true);
  // Always a central widget, if only an empty strip: without one, a QMainWindow gives the room
  // left between the side docks to those docks at its next layout (the docks in the middle shrank
  // to their minimum mid-episode); with one, the middle keeps it.
  centre_ = new QWidget(&window);
  centre_->setObjectName(QStringLiteral("workspaceCentre"));
  auto* centreLayout = new QVBoxLayout(centre_);
  centreLayout->setContentsMargins(0, 0, 0, 0);
  centre_->setMaximumHeight(0);
  window.setCentralWidget(centre_);
  for (QDockWidget* d : annotate_.docks)
    if (std::find(episode_.docks.begin(), episode_.docks.end(), d) == episode_.docks.end()) {
      d->hide();
      d->toggleViewAction()->setVisible(false);
    }
  retranslate();
}

QAction* WorkspaceSwitcher::action(Workspace w) const {
  return w == Workspace::Episode ? episodeAction_ : annotateAction_;
}

void WorkspaceSwitcher::retranslate() {
  toolBar_->setWindowTitle(tr("Workspace"));
  const auto keys = [](QAction* a) { return a->shortcut().toString(QKeySequence::NativeText); };
  episodeAction_->setText(tr("Episode"));
  episodeAction_->setToolTip(
      tr("The episode's views: camera, reasoning, affordance, policy, scene (%1)").arg(keys(episodeAction_)));
  annotateAction_->setText(tr("Annotate"));
  annotateAction_->setToolTip(tr("The annotation workbench: a part's box and affordance surface, into a part set (%1)")
                                  .arg(keys(annotateAction_)));
}

void WorkspaceSwitcher::switchTo(Workspace w) {
  if (w == current_) {
    action(w)->setChecked(true);
    return;
  }
  state(current_) = window_.saveState(version_);
  enter(w);
}

void WorkspaceSwitcher::enter(Workspace w) {
  current_ = w;
  const Layout& mine = layout(w);
  const Layout& other = layout(w == Workspace::Episode ? Workspace::Annotate : Workspace::Episode);
  const auto isMine = [&](QDockWidget* d) {
    return std::find(mine.docks.begin(), mine.docks.end(), d) != mine.docks.end();
  };
  // The central widget first: the docks' saved sizes were taken around it.
  QWidget* central = mine.central ? mine.central() : nullptr;
  if (central && central->parentWidget() != centre_) centre_->layout()->addWidget(central);
  for (QWidget* c : centre_->findChildren<QWidget*>(Qt::FindDirectChildrenOnly)) c->setVisible(c == central);
  centre_->setMaximumHeight(central ? QWIDGETSIZE_MAX : 0);
  for (QDockWidget* d : other.docks)
    if (!isMine(d)) d->hide();
  const QByteArray& saved = state(w);
  if (saved.isEmpty() || !window_.restoreState(saved, version_)) {
    for (QDockWidget* d : mine.docks) d->show();
    if (mine.firstLayout) mine.firstLayout();
  }
  // The View menu offers this workspace's docks only.
  for (QDockWidget* d : other.docks) d->toggleViewAction()->setVisible(isMine(d));
  for (QDockWidget* d : mine.docks) d->toggleViewAction()->setVisible(true);
  if (central) central->setFocus();
  action(w)->setChecked(true);
  Q_EMIT switched(w);
}

void WorkspaceSwitcher::restore(const QSettings& s, std::optional<Workspace> force) {
  window_.restoreState(s.value(settings::kMainWindowState).toByteArray(), version_);
  annotateState_ = s.value(settings::kAnnotateWindowState).toByteArray();
  const std::optional<Workspace> stored = workspaceFromKey(s.value(settings::kWorkspace).toString());
  switchTo(force.value_or(stored.value_or(Workspace::Episode)));
}

void WorkspaceSwitcher::save(QSettings& s) {
  state(current_) = window_.saveState(version_);
  if (!episodeState_.isEmpty()) s.setValue(settings::kMainWindowState, episodeState_);
  if (!annotateState_.isEmpty()) s.setValue(settings::kAnnotateWindowState, annotateState_);
  s.setValue(settings::kWorkspace, workspaceKey(current_));
}

} // namespace adarpg::widgets
