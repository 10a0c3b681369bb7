# The part affordance stage: part library, annotation, PointNet++ (libtorch), training.
# Torch headers stay inside this library's .cpp files; users see plain headers.
# PLY reading and writing (pcl_io lists no Qt or VTK in its pkg-config file).
pkg_check_modules(PCL_IO REQUIRED IMPORTED_TARGET pcl_io)
# Euclidean clusters for parts in several pieces (pcl_segmentation's pkg-config lists no Qt).
pkg_check_modules(PCL_SEGMENTATION REQUIRED IMPORTED_TARGET pcl_segmentation)
add_library(adarpg_affordance STATIC
  LabelledPart.h
  PointOps.h PointOps.cpp
  ViewFrame.h ViewFrame.cpp
  Annotation.h Annotation.cpp
  PartPieces.h PartPieces.cpp
  PartShapes.h PartShapes.cpp
  PartLibrary.h PartLibrary.cpp
  PointNet2.h PointNet2.cpp
  SetAbstraction.h SetAbstraction.cpp
  PartDataset.h PartDataset.cpp
  BoxFit.h BoxFit.cpp
  BoxGeometry.h BoxGeometry.cpp
  AnnotationSession.h AnnotationSession.cpp
  DatasetFolder.h DatasetFolder.cpp
  CloudFile.h CloudFile.cpp
  AffordanceTraining.h AffordanceTraining.cpp
  PartSetEvaluation.h PartSetEvaluation.cpp
  PointNetAffordance.h PointNetAffordance.cpp
)
# Eigen runs the layers' products on OpenMP threads (setComputeThreads).
find_package(OpenMP REQUIRED)
target_include_directories(adarpg_affordance PUBLIC ${PROJECT_SOURCE_DIR}) # includes name their library: "core/...", "sim/..."
target_link_libraries(adarpg_affordance
  PUBLIC Qt6::Core Eigen3::Eigen adarpg_common adarpg_geometry
  PRIVATE OpenMP::OpenMP_CXX Qt6::Gui PkgConfig::PCL PkgConfig::PCL_IO PkgConfig::PCL_SEGMENTATION nlohmann_json::nlohmann_json ${TORCH_LIBRARIES} ${CMAKE_DL_LIBS})
# Default weights, trained by `adarpg affordance train` and committed, ship inside the
# binary. Before they exist the model reports the missing resource by name.
set(ADARPG_WEIGHT_FILES "")
foreach(w part_affordance.pt whole_object_affordance.pt)
  if(EXISTS ${CMAKE_SOURCE_DIR}/resources/weights/${w})
    list(APPEND ADARPG_WEIGHT_FILES ${CMAKE_SOURCE_DIR}/resources/weights/${w})
  endif()
endforeach()
if(ADARPG_WEIGHT_FILES)
  qt_add_resources(adarpg_affordance "adarpg_weights"
    PREFIX "/"
    BASE ${CMAKE_SOURCE_DIR}/resources
    FILES ${ADARPG_WEIGHT_FILES})
endif()
