find_package(CURL REQUIRED)
# Errors and atomic folder writes, shared by every stage (the part library writes part sets).
# Bounded reading of files and JSON that may be hostile, too.
add_library(adarpg_common STATIC common/Error.h common/AtomicFolder.h common/AtomicFolder.cpp
  common/FileRead.h common/FileRead.cpp common/JsonRead.h common/JsonRead.cpp
  common/PrintableText.h common/PrintableText.cpp common/StaleFolders.h common/StaleFolders.cpp)
target_include_directories(adarpg_common PUBLIC ${PROJECT_SOURCE_DIR}) # includes name their library: "core/...", "sim/..."
target_link_libraries(adarpg_common PUBLIC Qt6::Core nlohmann_json::nlohmann_json)
# Normal estimation (PCL), shared by the perception stages and the part library.
add_library(adarpg_geometry STATIC geometry/CloudNormals.h geometry/CloudNormals.cpp)
target_include_directories(adarpg_geometry PUBLIC ${PROJECT_SOURCE_DIR}) # includes name their library: "core/...", "sim/..."
target_link_libraries(adarpg_geometry PUBLIC Eigen3::Eigen PRIVATE PkgConfig::PCL)
add_subdirectory(affordance)

add_library(adarpg_core STATIC
  geometry/Camera.h geometry/Camera.cpp
  geometry/Box.h geometry/BoxSuppression.h geometry/BoxSuppression.cpp geometry/Mask.h geometry/Mask.cpp
  geometry/TriangleMesh.h geometry/MeshPolyData.h
  geometry/PartCloud.h geometry/PartCloud.cpp
  geometry/MountSurface.h geometry/MountSurface.cpp
  geometry/FramePng.h geometry/FramePng.cpp
  geometry/FrameFolder.h geometry/FrameFolder.cpp
  perception/Grounding.h
  perception/OraclePerception.h perception/OraclePerception.cpp
  perception/PartRegions.h perception/PartRegions.cpp perception/PartRegionSteps.h perception/PartFacets.cpp
  perception/PartLexicon.h perception/PartLexicon.cpp perception/PartScoring.cpp
  perception/EmbeddedPerception.h perception/EmbeddedPerception.cpp
  perception/HttpPerception.h perception/HttpPerception.cpp
  perception/WordPiece.h perception/WordPiece.cpp
  perception/GroundingText.h perception/GroundingText.cpp
  perception/ModelInputs.h perception/ModelInputs.cpp
  perception/TorchScriptPerception.h
  perception/TorchModelFile.h perception/TorchModelFile.cpp
  perception/SamSegmenter.cpp
  perception/GroundingDinoGrounder.cpp
  affordance/AffordanceModel.h
  reasoning/Reasoner.h
  reasoning/OfflineReasoner.h reasoning/OfflineReasoner.cpp
  reasoning/HttpTransport.h reasoning/CurlHttpTransport.cpp
  reasoning/LlmError.h
  reasoning/RetryPolicy.h reasoning/RetryPolicy.cpp
  reasoning/OpenAiClient.h reasoning/OpenAiClient.cpp
  reasoning/ResponseStore.h reasoning/ResponseStore.cpp
  reasoning/CodeBlocks.h reasoning/CodeBlocks.cpp
  reasoning/Prompts.h reasoning/Prompts.cpp
  reasoning/OpenAiReasoner.h reasoning/OpenAiReasoner.cpp
  robot/Arm.h robot/Environment.h
  robot/BridgeProtocol.h robot/BridgeProtocol.cpp
  robot/BridgeSelfMask.h robot/BridgeSelfMask.cpp robot/SelfMask.h
  robot/FirstMotionGate.h robot/FirstMotionGate.cpp
  robot/RobotBridgeEnvironment.h robot/RobotBridgeEnvironment.cpp
  robot/RobotBridgeServer.h robot/RobotBridgeServer.cpp
  robot/RobotProbe.h robot/RobotProbe.cpp
  policy/PolicyRunner.h policy/PolicyRunner.cpp
  policy/SandboxProcess.h policy/SandboxProcess.cpp
  policy/PolicySession.h policy/PolicySession.cpp
  policy/StepGate.h policy/StepGate.cpp
  policy/PolicyBench.h policy/PolicyBench.cpp
  policy/PolicySource.h policy/PolicySource.cpp
  skills/SkillApi.h skills/SkillApi.cpp
  skills/GraspGeometry.h skills/GraspGeometry.cpp
  skills/PrimitiveSkills.h skills/PrimitiveSkills.cpp
  episode/Episode.h episode/Episode.cpp
  episode/EpisodeJson.h episode/EpisodeJson.cpp
  episode/EpisodeFolder.h episode/EpisodeFolder.cpp
  episode/EpisodeRerun.h episode/EpisodeRerun.cpp
  episode/BenchTable.h episode/BenchTable.cpp
  episode/BenchWorkers.h episode/BenchWorkers.cpp
  episode/ContentHashes.h episode/ContentHashes.cpp
  episode/BackendFactory.h episode/BackendFactory.cpp
  episode/FramePerception.h episode/FramePerception.cpp
)
target_include_directories(adarpg_core PUBLIC ${PROJECT_SOURCE_DIR}) # includes name their library: "core/...", "sim/..."
target_link_libraries(adarpg_core
  PUBLIC Qt6::Core Eigen3::Eigen adarpg_common adarpg_geometry
  PRIVATE adarpg_affordance Qt6::Gui PkgConfig::PCL nlohmann_json::nlohmann_json CURL::libcurl opencv_core opencv_imgproc opencv_imgcodecs
          PkgConfig::ZMQ
          ${TORCH_LIBRARIES})
# The policy sandbox runner, the embedded policies and the prompts ship inside the binary.
set(ADARPG_TASKS bottle pen pressure_cooker coffee_machine window door lamp microwave safe)
set(ADARPG_POLICY_FILES "")
foreach(task IN LISTS ADARPG_TASKS)
  list(APPEND ADARPG_POLICY_FILES ${CMAKE_SOURCE_DIR}/resources/policies/${task}.py)
endforeach()
# The general policy the offline reasoner writes for objects that are none of the nine tasks.
list(APPEND ADARPG_POLICY_FILES ${CMAKE_SOURCE_DIR}/resources/policies/general.py)
qt_add_resources(adarpg_core "adarpg_resources"
  PREFIX "/"
  BASE ${CMAKE_SOURCE_DIR}/resources
  FILES
    ${CMAKE_SOURCE_DIR}/resources/policy/sandbox_runner.py
    ${CMAKE_SOURCE_DIR}/resources/prompts/part_description.txt
    ${CMAKE_SOURCE_DIR}/resources/prompts/code_generation.txt
    ${ADARPG_POLICY_FILES})
