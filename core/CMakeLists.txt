add_library(adarpg_core STATIC
  common/Error.h
  geometry/Camera.h geometry/Camera.cpp
  geometry/PartCloud.h geometry/PartCloud.cpp
  perception/Grounding.h
  perception/OraclePerception.h perception/OraclePerception.cpp
  affordance/AffordanceModel.h
  reasoning/Reasoner.h
  reasoning/OfflineReasoner.h reasoning/OfflineReasoner.cpp
  robot/Arm.h robot/Environment.h
  policy/PolicyRunner.h policy/PolicyRunner.cpp
  skills/PrimitiveSkills.h skills/PrimitiveSkills.cpp
  episode/Episode.h episode/Episode.cpp
  episode/EpisodeJson.h episode/EpisodeJson.cpp
  episode/BackendFactory.h episode/BackendFactory.cpp
)
target_include_directories(adarpg_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adarpg_core
  PUBLIC Qt6::Core Eigen3::Eigen
  PRIVATE Qt6::Gui PkgConfig::PCL nlohmann_json::nlohmann_json)
# The policy sandbox runner and the prompts ship inside the binary.
qt_add_resources(adarpg_core "adarpg_resources"
  PREFIX "/"
  BASE ${CMAKE_SOURCE_DIR}/resources
  FILES
    ${CMAKE_SOURCE_DIR}/resources/policy/sandbox_runner.py
    ${CMAKE_SOURCE_DIR}/resources/policies/bottle.py)
