cmake_minimum_required(VERSION 3.20)
project(poroheart VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSc REQUIRED IMPORTED_TARGET PETSc)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOLegacy IOImage)
find_library(GMSH_LIBRARY NAMES gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
# Checkpoints through PETSc's HDF5 viewer: parallel HDF5 (Debian libhdf5-openmpi-dev).
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)
# CVODE for the cell models (Debian libsundials-dev; only src/time/cell_cvode.cpp includes it).
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
# muParser for activation signals given as expressions (Debian libmuparser-dev; only
# models/activation/activation_signal.cpp includes it).
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

# The engine, the models and the fiber tools form one library; the CLI and tests link it.
file(GLOB_RECURSE PH_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/*.cpp ${CMAKE_SOURCE_DIR}/models/*.cpp ${CMAKE_SOURCE_DIR}/fibers/*.cpp)
list(FILTER PH_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
add_library(poroheart_core STATIC ${PH_SOURCES})
target_include_directories(poroheart_core PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR} ${GMSH_INCLUDE_DIR})
target_compile_definitions(poroheart_core PUBLIC PORO_VERSION="${PROJECT_VERSION}" EIGEN_NO_DEBUG)
target_compile_options(poroheart_core PRIVATE -Wall -Wextra)
target_link_libraries(poroheart_core PUBLIC PkgConfig::PETSc MPI::MPI_CXX Eigen3::Eigen yaml-cpp
  nlohmann_json::nlohmann_json ${VTK_LIBRARIES} ${GMSH_LIBRARY} PkgConfig::HDF5)
target_link_libraries(poroheart_core PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsoldense PkgConfig::MUPARSER)
vtk_module_autoinit(TARGETS poroheart_core MODULES ${VTK_LIBRARIES})

add_executable(poroheart src/app/main.cpp)
target_link_libraries(poroheart PRIVATE poroheart_core)
set_target_properties(poroheart PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

enable_testing()
add_subdirectory(tests)
