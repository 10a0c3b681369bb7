#pragma once
/// Every QSettings key the console reads or writes, in one place so that none is spelled twice.

namespace adarpg::settings {

inline constexpr char kOrganization[] = "AdaRPG";
inline constexpr char kApplication[] = "adarpg-console";

inline constexpr char kMainWindowGeometry[] = "mainWindow/geometry";
/// The episode workspace's docks and toolbars (QMainWindow::saveState).
inline constexpr char kMainWindowState[] = "mainWindow/state";
/// The annotate workspace's (widgets/window/Workspaces.h).
inline constexpr char kAnnotateWindowState[] = "mainWindow/annotateState";
/// The workspace the window shows: "episode" or "annotate".
inline constexpr char kWorkspace[] = "mainWindow/workspace";
/// Bumped when the docks or toolbars change, so a stale saved layout is not restored.
inline constexpr int kMainWindowStateVersion = 3;
/// View > Show all proposal boxes: the camera draws every grounded box, not the suppressed set.
inline constexpr char kShowAllBoxes[] = "view/showAllProposalBoxes";

inline constexpr char kLastTask[] = "episode/lastTask";
inline constexpr char kLastSeed[] = "episode/lastSeed";

// Backends and their endpoints (Settings dialog; read by ConsoleSettings.h). The API key is
// never a setting: it comes from the environment variable OPENAI_API_KEY only.
inline constexpr char kReasoner[] = "backends/reasoner";     ///< offline | openai
inline constexpr char kGrounder[] = "backends/grounder";     ///< oracle | embedded | ...
inline constexpr char kPython[] = "backends/python";         ///< sandbox interpreter; empty: python3
inline constexpr char kVariant[] = "backends/variant";       ///< full | no-prompt | no-affordance
inline constexpr char kGrounderUrl[] = "grounder/serverUrl"; ///< grounder http; empty: $ADARPG_GROUNDER_URL
// Model files (TorchScriptChoice; an empty path falls back to the environment variable named in
// core/episode/BackendFactory.h) and the part affordance weights (empty: the embedded ones).
inline constexpr char kSamEncoder[] = "models/samEncoder";
inline constexpr char kSamDecoder[] = "models/samDecoder";
inline constexpr char kGroundingDino[] = "models/groundingDino";
inline constexpr char kBertVocab[] = "models/bertVocab";
inline constexpr char kBoxThreshold[] = "models/boxThreshold";
inline constexpr char kTextThreshold[] = "models/textThreshold";
inline constexpr char kAffordanceWeights[] = "models/affordanceWeights";
inline constexpr char kLlmBaseUrl[] = "llm/baseUrl"; ///< empty: $OPENAI_BASE_URL or OpenAI
inline constexpr char kLlmModel[] = "llm/model";
inline constexpr char kLlmTimeoutS[] = "llm/timeoutSeconds";
inline constexpr char kLlmMode[] = "llm/mode";           ///< live | record | replay
inline constexpr char kLlmStoreDir[] = "llm/storeDir";   ///< response store (record/replay)
inline constexpr char kLlmPromptDir[] = "llm/promptDir"; ///< edited prompt files; empty: embedded
/// The robot the console's episodes run on: empty for the simulator in process, or a robot
/// bridge server's tcp://HOST:PORT (docs/robot.md; `adarpg episode --robot`).
inline constexpr char kRobotUrl[] = "robot/url";
// Skill thresholds and step sizes (SkillParams).
inline constexpr char kScoreThreshold[] = "skills/scoreThreshold";
inline constexpr char kSuccessFraction[] = "skills/successFraction";
inline constexpr char kTranslationStepM[] = "skills/translationStepMetres";
inline constexpr char kRotationStepDeg[] = "skills/rotationStepDegrees";

// Tools > Train affordance model: the last run's weights file and part set folder.
inline constexpr char kTrainingWeightsFile[] = "training/weightsFile";
inline constexpr char kTrainingDataDir[] = "training/dataDir";
/// The held-out part set the annotation workbench compares retrained weights on.
inline constexpr char kComparisonHeldOutDir[] = "training/heldOutDir";

/// "en" or "zh_CN", chosen in the Language menu; --language overrides it for one run.
inline constexpr char kLanguage[] = "ui/language";

} // namespace adarpg::settings
