cmake_minimum_required(VERSION 3.22)
project(adarpg VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Qt's signals/slots/emit macros collide with torch headers: keywords are off everywhere.
add_compile_definitions(QT_NO_KEYWORDS)
# Every target of the project is built with the common warnings on.
add_compile_options(-Wall -Wextra)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Test LinguistTools)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's pcl_*.pc files list no Qt (PCL's CMake config drags VTK's Qt5 module in).
pkg_check_modules(PCL REQUIRED IMPORTED_TARGET pcl_common pcl_features pcl_search pcl_kdtree pcl_filters)
# Bullet's CMake config has relative include paths; pkg-config is reliable.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
# The robot bridge (core/robot): ZeroMQ, with cppzmq's header-only C++ API.
pkg_check_modules(ZMQ REQUIRED IMPORTED_TARGET libzmq)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonTransforms FiltersSources RenderingCore RenderingOpenGL2
  # URDF mesh files (sim/physics/MeshFile.cpp)
  IOGeometry IOPLY
  # the console's 3D views (widgets/)
  CommonColor FiltersCore RenderingUI RenderingAnnotation RenderingFreeType InteractionStyle
  # the annotation workbench's box handles (vtkBoxWidget2)
  InteractionWidgets)
# OpenCV: only these three modules (highgui links Qt5). After VTK: loaded before it, its
# config leaves VTK's MPI module unresolved.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
# libtorch (Debian's CPU build): one find for every torch user (affordance network, ...).
if(NOT Torch_FOUND)
  find_package(Torch REQUIRED)
endif()

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_subdirectory(core)
add_subdirectory(sim)
if(EXISTS ${CMAKE_SOURCE_DIR}/widgets/CMakeLists.txt)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(bench)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
