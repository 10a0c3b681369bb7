#include "widgets/panels/CameraPanel.h"

#include "widgets/views/CameraView.h"

#include <QAction>
#include <QActionGroup>
#include <QEvent>
#include <QToolBar>
#include <QVBoxLayout>

namespace adarpg::widgets {

CameraPanel::CameraPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("cameraPanel"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  auto* bar = new QToolBar(this);
  bar->setObjectName(QStringLiteral("cameraChannelBar"));
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  auto* group = new QActionGroup(this);
  group->setExclusive(true);
  rgb_ = bar->addAction(QString());
  rgb_->setObjectName(QStringLiteral("actionCameraRgb"));
  depth_ = bar->addAction(QString());
  depth_->setObjectName(QStringLiteral("actionCameraDepth"));
  for (QAction* a : {rgb_, depth_}) {
    a->setCheckable(true);
    group->addAction(a);
  }
  rgb_->setChecked(true);
  // The keys work wherever the camera dock has focus, not across the whole window (Space
  // and the letters belong to the episode and the editors there).
  rgb_->setShortcut(QKeySequence(Qt::Key_1));
  depth_->setShortcut(QKeySequence(Qt::Key_2));
  for (QAction* a : {rgb_, depth_}) a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  layout->addWidget(bar);
  view_ = new CameraView(this);
  view_->setFocusPolicy(Qt::ClickFocus);
  layout->addWidget(view_, 1);

  connect(rgb_, &QAction::triggered, this, [this] { view_->setChannel(CameraView::Channel::Rgb); });
  connect(depth_, &QAction::triggered, this, [this] { view_->setChannel(CameraView::Channel::Depth); });
  connect(view_, &CameraView::channelChanged, this,
          [this](CameraView::Channel c) { (c == CameraView::Channel::Depth ? depth_ : rgb_)->setChecked(true); });
  retranslate();
}

void CameraPanel::retranslate() {
  rgb_->setText(tr("RGB"));
  rgb_->setToolTip(tr("Show the colour image (1)"));
  depth_->setText(tr("Depth"));
  depth_->setToolTip(tr("Show the depth image, colour-mapped; a grey checkerboard marks pixels without depth (2)"));
}

void CameraPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

} // namespace adarpg::widgets
