# The operator console's views and panels. Widgets see only core's interfaces; the app
# hands in the simulator through an Environment factory. Sources are grouped by kind; includes
# name the group ("views/CameraView.h").
add_library(adarpg_widgets STATIC
  # views: what shows the episode's images, clouds and scene
  views/CameraView.h views/CameraView.cpp
  views/VtkView.h views/VtkView.cpp
  views/VtkRenderThread.h views/VtkRenderThread.cpp
  views/AffordanceView.h views/AffordanceView.cpp
  views/SceneView.h views/SceneView.cpp
  views/RecordView.h views/RecordView.cpp
  views/DepthColouring.h views/DepthColouring.cpp
  views/StatusLine.h views/StatusLine.cpp
  # panels: the docks' text and list content
  panels/DescriptionPanel.h panels/DescriptionPanel.cpp
  panels/PolicyPanel.h panels/PolicyPanel.cpp
  panels/PolicyEditor.h panels/PolicyEditor.cpp
  panels/PythonHighlighter.h panels/PythonHighlighter.cpp
  panels/StageListPanel.h panels/StageListPanel.cpp
  panels/SkillCallsPanel.h panels/SkillCallsPanel.cpp
  panels/LogPanel.h panels/LogPanel.cpp
  panels/ReasoningPanel.h panels/ReasoningPanel.cpp
  panels/TimelinePanel.h panels/TimelinePanel.cpp
  panels/BenchmarkPanel.h panels/BenchmarkPanel.cpp
  panels/CameraPanel.h panels/CameraPanel.cpp
  panels/LossChart.h panels/LossChart.cpp
  # dialogs
  dialogs/SettingsDialog.h dialogs/SettingsDialog.cpp
  dialogs/NewEpisodeDialog.h dialogs/NewEpisodeDialog.cpp
  dialogs/ShortcutsDialog.h dialogs/ShortcutsDialog.cpp
  dialogs/BenchmarkRunDialog.h dialogs/BenchmarkRunDialog.cpp
  dialogs/AffordanceTrainingDialog.h dialogs/AffordanceTrainingDialog.cpp
  dialogs/AffordanceComparisonDialog.h dialogs/AffordanceComparisonDialog.cpp
  dialogs/ChoiceCombo.h dialogs/ChoiceCombo.cpp
  # reactions: the user actions beyond wiring
  reactions/Reaction.h reactions/Reaction.cpp
  reactions/RerunReaction.h reactions/RerunReaction.cpp
  reactions/SettingsReaction.h reactions/SettingsReaction.cpp
  reactions/RobotReaction.h reactions/RobotReaction.cpp
  reactions/NewEpisodeReaction.h reactions/NewEpisodeReaction.cpp
  reactions/BenchmarkReaction.h reactions/BenchmarkReaction.cpp
  reactions/RecordFolderReaction.h reactions/RecordFolderReaction.cpp
  reactions/AnnotatePartReaction.h reactions/AnnotatePartReaction.cpp
  # session: the episode thread, its state, stored settings and long jobs (no widgets)
  session/EpisodeSession.h session/EpisodeSession.cpp
  session/RobotLink.h session/RobotLink.cpp
  session/RobotEnvironment.h session/RobotEnvironment.cpp
  session/SessionActivity.h session/SessionActivity.cpp
  session/EpisodeWorker.h session/EpisodeWorker.cpp
  session/EpisodeMetaTypes.h
  session/EpisodeMoment.h session/EpisodeMoment.cpp
  session/ConsoleSettings.h session/ConsoleSettings.cpp
  session/SettingsKeys.h
  session/StageRerun.h session/StageRerun.cpp
  session/BenchmarkRunJob.h session/BenchmarkRunJob.cpp
  session/AffordanceTrainingJob.h session/AffordanceTrainingJob.cpp
  session/AffordanceComparisonJob.h session/AffordanceComparisonJob.cpp
  session/ThreadPriority.h session/ThreadPriority.cpp
  session/JobThread.h session/JobThread.cpp
  # window: the main window and its bars and menus
  window/MainWindow.h window/MainWindow.cpp window/MainWindowSession.cpp window/MainWindowWorkspaces.cpp
  window/Workspaces.h window/Workspaces.cpp
  window/EpisodeToolBar.h window/EpisodeToolBar.cpp
  window/EpisodeStatusBar.h window/EpisodeStatusBar.cpp
  window/LanguageMenu.h window/LanguageMenu.cpp
  window/ConsoleIcons.h window/ConsoleIcons.cpp
  window/WindowScreenshot.h window/WindowScreenshot.cpp
)
# The annotation workbench: a part cloud, its box and surface, the brush, the part set.
target_sources(adarpg_widgets PRIVATE
  annotate/AnnotationCamera.h
  annotate/AnnotationDocument.h annotate/AnnotationDocument.cpp
  annotate/AnnotationView.h annotate/AnnotationView.cpp
  annotate/BoxFields.h annotate/BoxFields.cpp
  annotate/RetrainCompare.h annotate/RetrainCompare.cpp
  annotate/AnnotationWorkbench.h annotate/AnnotationWorkbench.cpp
  annotate/AnnotateWorkspace.h annotate/AnnotateWorkspace.cpp
  annotate/LinkPickerDialog.h annotate/LinkPickerDialog.cpp
)
target_include_directories(adarpg_widgets PUBLIC ${PROJECT_SOURCE_DIR}) # includes name their library: "core/...", "sim/..."
find_package(Qt6 REQUIRED COMPONENTS OpenGL OpenGLWidgets Concurrent Charts)
# The 3D views draw through VTK's generic OpenGL window into a framebuffer object on a render thread; VTK's own Qt
# module (Qt 5) is never linked. The modules are found, by name, in the top-level CMakeLists.
set(ADARPG_WIDGETS_VTK VTK::CommonCore VTK::CommonDataModel VTK::CommonColor VTK::FiltersCore
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingUI
  VTK::RenderingAnnotation VTK::RenderingFreeType VTK::InteractionStyle VTK::InteractionWidgets VTK::CommonTransforms)
# adarpg_affordance: the console trains the part affordance model as 'adarpg affordance train' does.
target_link_libraries(adarpg_widgets PUBLIC adarpg_core Qt6::Widgets Qt6::OpenGLWidgets PRIVATE adarpg_affordance Qt6::Concurrent Qt6::Charts ${ADARPG_WIDGETS_VTK}
  opencv_core opencv_imgproc) # the depth colour map; only these modules: highgui links Qt 5
vtk_module_autoinit(TARGETS adarpg_widgets MODULES ${ADARPG_WIDGETS_VTK})

# The console's measurements (adarpg_widgets_measure), apart: only they need Qt Test.
add_subdirectory(measure)

# The window's and the toolbar's icons (":/icons"), drawn for this console as SVG.
file(GLOB ADARPG_ICON_FILES ${CMAKE_SOURCE_DIR}/resources/icons/*.svg)
qt_add_resources(adarpg_widgets "adarpg_icons" PREFIX "/" BASE ${CMAKE_SOURCE_DIR}/resources FILES ${ADARPG_ICON_FILES})

# English is the source language; Simplified Chinese ships as an embedded .qm (":/i18n").
# lupdate scans exactly SOURCES when it is given: every widget source, in every group, and the
# console's own sources.
file(GLOB_RECURSE ADARPG_TRANSLATED_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
qt_add_translations(adarpg_widgets
  TS_FILES ${CMAKE_SOURCE_DIR}/translations/adarpg_zh_CN.ts
  SOURCES ${ADARPG_TRANSLATED_SOURCES} ${CMAKE_SOURCE_DIR}/app/console_main.cpp ${CMAKE_SOURCE_DIR}/app/ConsoleLaunch.cpp)
