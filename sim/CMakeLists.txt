add_library(adarpg_sim STATIC
  SimScene.h SimScene.cpp SceneSnapshot.cpp
  ObjectFiles.h ObjectFiles.cpp
  physics/World.h physics/World.cpp physics/UrdfPose.h
  physics/CollisionShapes.h physics/CollisionShapes.cpp
  physics/FaceContacts.h physics/FaceContacts.cpp
  physics/MeshFile.h physics/MeshFile.cpp physics/UrdfGeometry.h physics/UrdfGeometry.cpp
  physics/MeshHeader.h physics/MeshHeader.cpp physics/FileCache.h
  physics/MeshMaterials.h physics/MeshMaterials.cpp physics/MtlFile.h physics/MtlFile.cpp
  physics/TextureFile.h physics/TextureFile.cpp
  arm/KinematicChain.h arm/KinematicChain.cpp
  arm/ArmPaths.h arm/ArmPaths.cpp
  arm/GraspAssist.h arm/GraspAssist.cpp
  arm/SimArm.h arm/SimArm.cpp
  arm/NullSpace.h arm/NullSpace.cpp
  arm/ArmSelfMask.h arm/ArmSelfMask.cpp
  objects/ArticulatedObject.h
  objects/Expression.h objects/Expression.cpp
  objects/ObjectReader.h
  objects/FieldCheck.h objects/FieldCheck.cpp
  objects/JointOverrides.h objects/JointOverrides.cpp
  objects/ScrewThreads.h objects/ScrewThreads.cpp
  objects/Placement.h objects/Placement.cpp
  objects/ObjectDescription.h objects/ObjectDescription.cpp
  objects/UrdfWriter.h objects/UrdfWriter.cpp
  objects/Mechanism.h objects/Mechanism.cpp
  objects/JointSweep.h objects/JointSweep.cpp
  objects/DeclaredObject.h objects/DeclaredObject.cpp
  objects/ObjectExport.h objects/ObjectExport.cpp
  objects/LinkSurface.h objects/LinkSurface.cpp
  objects/ModelLinks.h objects/ModelLinks.cpp
  render/Visuals.h
  render/EglContext.h render/EglContext.cpp
  render/ShapeSource.h render/ShapeSource.cpp
  render/VtkOutputFilter.h render/VtkOutputFilter.cpp
  render/OffscreenRenderer.h render/OffscreenRenderer.cpp
)
target_include_directories(adarpg_sim PUBLIC ${PROJECT_SOURCE_DIR}) # includes name their library: "core/...", "sim/..."
target_link_libraries(adarpg_sim
  PUBLIC adarpg_core
  PRIVATE Qt6::Gui PkgConfig::BULLET PkgConfig::URDFDOM PkgConfig::EGL nlohmann_json::nlohmann_json ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS adarpg_sim MODULES ${VTK_LIBRARIES})
qt_add_resources(adarpg_sim "adarpg_sim_resources"
  PREFIX "/"
  BASE ${CMAKE_SOURCE_DIR}/resources
  FILES
    ${CMAKE_SOURCE_DIR}/resources/robots/arm7.urdf
    ${CMAKE_SOURCE_DIR}/resources/objects/bottle.json
    ${CMAKE_SOURCE_DIR}/resources/objects/pressure_cooker.json
    ${CMAKE_SOURCE_DIR}/resources/objects/pen.json
    ${CMAKE_SOURCE_DIR}/resources/objects/lamp.json
    ${CMAKE_SOURCE_DIR}/resources/objects/door.json
    ${CMAKE_SOURCE_DIR}/resources/objects/window.json
    ${CMAKE_SOURCE_DIR}/resources/objects/microwave.json
    ${CMAKE_SOURCE_DIR}/resources/objects/safe.json
    ${CMAKE_SOURCE_DIR}/resources/objects/coffee_machine.json
    ${CMAKE_SOURCE_DIR}/resources/sim_policies/bottle_naive.py
    ${CMAKE_SOURCE_DIR}/resources/sim_policies/pressure_cooker_naive.py
    ${CMAKE_SOURCE_DIR}/resources/sim_policies/pen_naive.py
    ${CMAKE_SOURCE_DIR}/resources/sim_policies/lamp_naive.py
    ${CMAKE_SOURCE_DIR}/resources/sim_policies/door_naive.py
    ${CMAKE_SOURCE_DIR}/resources/sim_policies/window_naive.py
    ${CMAKE_SOURCE_DIR}/resources/sim_policies/microwave_naive.py
    ${CMAKE_SOURCE_DIR}/resources/sim_policies/safe_naive.py
    ${CMAKE_SOURCE_DIR}/resources/sim_policies/coffee_machine_naive.py)
