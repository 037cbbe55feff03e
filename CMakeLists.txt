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
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersGeneral IOXML IOLegacy IOImage)
# Checkpoints through PETSc's HDF5 viewer: parallel HDF5 (Debian libhdf5-openmpi-dev).
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)
# CVODE for the cell models (Debian libsundials-dev; only src/ode/cell_cvode.cpp includes it).
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
# muParser for expressions in the config (Debian libmuparser-dev; only src/core/expression.cpp
# includes it).
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

# Layers, bottom up (docs/architecture.md). Each is a library that links only layers below it
# and sees only their headers: an include of "<layer>/x.hpp" resolves through
# build/layers/<layer>/<layer>, a link to the layer's sources, which a target gets only by linking
# that layer. An include from a lower layer into a higher one does not compile
# (tests/layers/, ctest layer_include_check).
function(poroheart_layer name dir)
  set(view ${CMAKE_BINARY_DIR}/layers/${name})
  file(MAKE_DIRECTORY ${view})
  file(CREATE_LINK ${dir} ${view}/${name} SYMBOLIC)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(FILTER sources EXCLUDE REGEX ".*/src/app/(main|blas_gemv_forwarding)\\.cpp$")
  add_library(ph_${name} STATIC ${sources})
  target_include_directories(ph_${name} PUBLIC ${view})
  target_compile_options(ph_${name} PRIVATE -Wall -Wextra)
  target_link_libraries(ph_${name} PUBLIC ${ARGN})
endfunction()

poroheart_layer(core ${CMAKE_SOURCE_DIR}/src/core PkgConfig::PETSc MPI::MPI_CXX Eigen3::Eigen yaml-cpp ${VTK_LIBRARIES})
target_link_libraries(ph_core PRIVATE PkgConfig::MUPARSER)
target_compile_definitions(ph_core PUBLIC PORO_VERSION="${PROJECT_VERSION}" EIGEN_NO_DEBUG)
poroheart_layer(models ${CMAKE_SOURCE_DIR}/models ph_core)
poroheart_layer(mesh ${CMAKE_SOURCE_DIR}/src/mesh ph_core)
poroheart_layer(io ${CMAKE_SOURCE_DIR}/src/io ph_mesh PkgConfig::HDF5)
poroheart_layer(fem ${CMAKE_SOURCE_DIR}/src/fem ph_mesh)
poroheart_layer(fibers ${CMAKE_SOURCE_DIR}/fibers ph_models ph_fem ph_io)
poroheart_layer(ode ${CMAKE_SOURCE_DIR}/src/ode ph_models)
target_link_libraries(ph_ode PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsoldense)
poroheart_layer(solve ${CMAKE_SOURCE_DIR}/src/solve ph_io)
poroheart_layer(physics ${CMAKE_SOURCE_DIR}/src/physics ph_fibers ph_ode ph_solve)
poroheart_layer(coupling ${CMAKE_SOURCE_DIR}/src/coupling ph_physics)
poroheart_layer(time ${CMAKE_SOURCE_DIR}/src/time ph_coupling)
poroheart_layer(verification ${CMAKE_SOURCE_DIR}/src/verification ph_models)
poroheart_layer(output ${CMAKE_SOURCE_DIR}/src/output ph_time ph_verification)
poroheart_layer(scene ${CMAKE_SOURCE_DIR}/src/scene ph_output nlohmann_json::nlohmann_json)
poroheart_layer(app ${CMAKE_SOURCE_DIR}/src/app ph_scene)
foreach(layer core models mesh io fem fibers ode solve physics coupling time verification output scene app)
  vtk_module_autoinit(TARGETS ph_${layer} MODULES ${VTK_LIBRARIES})
endforeach()

# Everything below the command line, for the tests.
add_library(poroheart_core INTERFACE)
target_link_libraries(poroheart_core INTERFACE ph_app)

# The executable's own dgemm_ (DGEMM with one column as DGEMV, for MUMPS's solves) is exported, so
# that the shared libraries' calls find it before the BLAS (src/app/blas_gemv_forwarding.cpp).
add_executable(poroheart src/app/main.cpp src/app/blas_gemv_forwarding.cpp)
target_link_libraries(poroheart PRIVATE ph_app)
target_link_options(poroheart PRIVATE -Wl,--export-dynamic-symbol=dgemm_)
set_target_properties(poroheart PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

enable_testing()
add_subdirectory(tests)
