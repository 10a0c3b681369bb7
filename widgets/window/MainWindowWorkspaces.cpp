// The main window's workspaces: Episode (the docks of buildDocks()) and Annotate (the
// annotation workbench with the log under it), and Annotate this part between them.
#include "widgets/window/MainWindow.h"

#include "widgets/annotate/AnnotateWorkspace.h"
#include "widgets/annotate/AnnotationWorkbench.h"
#include "widgets/panels/LogPanel.h"
#include "widgets/reactions/AnnotatePartReaction.h"
#include "widgets/reactions/RecordFolderReaction.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/views/AffordanceView.h"
#include "widgets/window/EpisodeToolBar.h"

#include <QAction>
#include <QDockWidget>
#include <QToolBar>

namespace adarpg::widgets {

void MainWindow::buildWorkspaces(ModelLinkSource modelLinks) {
  annotate_ = new AnnotateWorkspace(std::move(modelLinks), this);
  connect(annotate_, &AnnotateWorkspace::errorOccurred, this, &MainWindow::reportError);
  connect(annotate_, &AnnotateWorkspace::message, log_, &LogPanel::appendInfo);
  // Weights retrained in the workbench and chosen there make this window's next episode's
  // backends. Connected when the workbench is made: it is made on first use, not at start-up.
  connect(annotate_, &AnnotateWorkspace::workbenchMade, this, [this](AnnotationWorkbench* workbench) {
    connect(workbench, &AnnotationWorkbench::affordanceWeightsChosen, this, [this](const QString& weights) {
      if (!settings_->applyAffordanceWeights(weights))
        log_->appendInfo(tr("annotate"), tr("the backends are busy: the chosen weights are stored for New episode with "
                                            "backends and the next start"));
    });
  });

  WorkspaceSwitcher::Layout episode;
  for (const auto& [which, d] : docks_) episode.docks.push_back(d);
  WorkspaceSwitcher::Layout annotate;
  annotate.docks = {dock(Dock::Log)};
  annotate.central = [this] { return annotate_->workbench(); };
  annotate.firstLayout = [this] {
    // The log under the workbench, low: what the sampling and a running episode report.
    addDockWidget(Qt::BottomDockWidgetArea, dock(Dock::Log));
    resizeDocks({dock(Dock::Log)}, {150}, Qt::Vertical);
  };
  workspaces_ = new WorkspaceSwitcher(*this, std::move(episode), std::move(annotate), settings::kMainWindowStateVersion);
  insertToolBar(toolBar_, workspaces_->toolBar()); // first in the row: it always fits

  connect(workspaces_, &WorkspaceSwitcher::switched, this, &MainWindow::showWorkspaceActions);

  annotatePart_ = new AnnotatePartReaction(this);
  affordance_->addFooterAction(annotatePart_->action());
  connect(annotatePart_, &AnnotatePartReaction::annotateRequested, this,
          [this](const PartCloud& cloud, const QString& what) {
            workspaces_->switchTo(Workspace::Annotate);
            if (annotate_->openPart(cloud, what))
              log_->appendInfo(tr("annotate"),
                               tr("opened the part cloud of %1 (%2 points)").arg(what).arg(cloud.size()));
          });
  showWorkspaceActions(Workspace::Episode);
}

void MainWindow::showWorkspaceActions(Workspace w) {
  const bool episode = w == Workspace::Episode;
  // Ctrl+O and Ctrl+S are the workbench's Open cloud and Save part there.
  folders_->openAction()->setVisible(episode);
  folders_->saveAction()->setVisible(episode);
  annotate_->openModelAction()->setVisible(!episode);
}

void MainWindow::showAffordance(std::shared_ptr<const EpisodeRecord> record) {
  annotatePart_->setRecord(record);
  affordance_->showRecord(std::move(record));
}

} // namespace adarpg::widgets
