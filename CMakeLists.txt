cmake_minimum_required(VERSION 3.22)
project(hphs_sim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HPHS_BUILD_TESTS "Build the unit tests" ON)
option(HPHS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HPHS_FUZZ "Build the libFuzzer targets (clang; implies the sanitizers)" OFF)
if(HPHS_FUZZ)
  set(HPHS_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(HPHS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(assimp 5 REQUIRED)

add_compile_options(-Wall -Wextra)
include(GNUInstallDirs)

# One library per source folder, dependencies one way (README, Layout):
#   sim/core -> sim/truth, sim/mapping -> planner/navigation -> planner/common
#   -> planner/<each planner> -> app
# A folder's library is an OBJECT library (hphs_object_library below). The
# libraries a plugin links (planner/common/plugin.h) are shared and made of
# them: libhphs_sim (sim/core, sim/truth, sim/mapping) and libhphs_planner
# (planner/navigation, planner/common, every built-in planner), so that a
# plugin and hphs-sim share one registry and one copy of each helper.
# Calls inside a library stay direct and inlinable, as in an executable.
set(HPHS_LIB_OPTIONS $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
function(hphs_object_library target)
  add_library(${target} OBJECT ${ARGN})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE ${HPHS_LIB_OPTIONS})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
endfunction()
function(hphs_shared_library target export_name)
  set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    EXPORT_NAME ${export_name} INSTALL_RPATH "$ORIGIN" LINKER_LANGUAGE CXX LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hphs_sim>)
endfunction()

# sim/: the shared types, the simulated truth and the robot's map. Produces data.
add_subdirectory(sim)
# planner/: consumes a map, a pose and a scan; never includes Box2D.
add_subdirectory(planner)

# app/: the runner that wires them, outputs and the command line.
add_library(hphs_app STATIC
  app/config.cc
  app/plugins.cc
  app/derived_params.cc
  app/robot_profile.cc
  app/runner.cc
  app/session.cc
  app/outputs.cc
  app/output_dir.cc
  app/python_planners.cc
  app/render/canvas.cc
  app/render/map_render.cc
  app/video.cc
  app/debug_dump.cc
  app/batch.cc
  app/aggregate.cc)
target_link_libraries(hphs_app PUBLIC hphs_planner hphs_import PRIVATE nlohmann_json::nlohmann_json
  opencv_core opencv_imgproc stb ${CMAKE_DL_LIBS})
target_include_directories(hphs_app SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# The video encoder: a module loaded only for --video (app/video_module.h).
add_library(hphs_video MODULE app/video_module.cc)
target_link_libraries(hphs_video PRIVATE opencv_core opencv_imgproc opencv_videoio)
target_include_directories(hphs_video PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(hphs_video SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(hphs_video PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(hphs_app PRIVATE HPHS_VIDEO_MODULE_PATH="$<TARGET_FILE:hphs_video>"
  HPHS_INSTALLED_VIDEO_MODULE="../${CMAKE_INSTALL_LIBDIR}/hphs_sim/libhphs_video.so"
  HPHS_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/configs/robots")

# python/: the hphs_sim Python module (pybind11, Debian's /usr/bin/python3
# and numpy) in build/python/, and libhphs_python.so, the bridge that embeds
# the interpreter for `--planner py:module:Class`: hphs-sim loads it only
# then (app/python_planners.h), so hphs-sim itself never links libpython.
# Not built under the sanitizers: the extension would need libasan preloaded
# into an uninstrumented interpreter.
option(HPHS_PYTHON "Build the hphs_sim Python module and Python planners (python3-dev, pybind11-dev)" ON)
set(HPHS_PYTHON_BUILT OFF)
if(HPHS_PYTHON AND NOT HPHS_SANITIZE)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, with its numpy; not a pyenv one first on PATH
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module Development.Embed)
  find_package(pybind11 2.6 CONFIG)
  if(Python3_FOUND AND pybind11_FOUND)
    set(HPHS_PYTHON_BUILT ON)
  else()
    message(WARNING "hphs_sim Python module not built: needs python3-dev and pybind11-dev (scripts/deps.sh)")
  endif()
endif()
if(HPHS_PYTHON_BUILT)
  set_target_properties(hphs_app hphs_import PROPERTIES POSITION_INDEPENDENT_CODE ON)
  set(HPHS_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
  set(HPHS_PYTHON_INSTALL_DIR lib/python3/dist-packages)
  pybind11_add_module(hphs_sim_core MODULE NO_EXTRAS python/module.cc python/py_planner.cc)
  target_link_libraries(hphs_sim_core PRIVATE hphs_app)
  target_include_directories(hphs_sim_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(hphs_sim_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  set_target_properties(hphs_sim_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${HPHS_PYTHON_DIR}/hphs_sim
    INSTALL_RPATH "$ORIGIN/../../../../${CMAKE_INSTALL_LIBDIR}")
  set(HPHS_PYTHON_SOURCES __init__.py env.py spaces.py)
  foreach(f ${HPHS_PYTHON_SOURCES})
    configure_file(python/hphs_sim/${f} ${HPHS_PYTHON_DIR}/hphs_sim/${f} COPYONLY)
  endforeach()
  add_library(hphs_python MODULE python/cli_bridge.cc)
  target_link_libraries(hphs_python PRIVATE pybind11::embed)
  set_target_properties(hphs_python PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_compile_definitions(hphs_app PRIVATE HPHS_PYTHON_BRIDGE_PATH="$<TARGET_FILE:hphs_python>"
    HPHS_PYTHON_PACKAGE_PATH="${HPHS_PYTHON_DIR}"
    HPHS_INSTALLED_PYTHON_BRIDGE="../${CMAKE_INSTALL_LIBDIR}/hphs_sim/libhphs_python.so"
    HPHS_INSTALLED_PYTHON_PACKAGE_DIR="../${HPHS_PYTHON_INSTALL_DIR}")
endif()

add_executable(hphs-sim app/main.cc)
add_dependencies(hphs-sim hphs_video)
if(HPHS_PYTHON_BUILT)
  add_dependencies(hphs-sim hphs_python hphs_sim_core)
endif()
target_link_libraries(hphs-sim PRIVATE hphs_app CLI11::CLI11)
set_target_properties(hphs-sim PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# cmake --install: the program, its video module, the libraries a plugin
# links with their public headers, and a CMake package
# (find_package(hphs_sim) gives hphs_sim::planner; examples/cpp_planner/).
include(CMakePackageConfigHelpers)
install(TARGETS hphs-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS hphs_video LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/hphs_sim)
install(TARGETS hphs_sim hphs_planner EXPORT hphs_simTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY sim planner DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hphs_sim FILES_MATCHING PATTERN "*.h"
  PATTERN "import" EXCLUDE)
if(HPHS_PYTHON_BUILT)
  install(TARGETS hphs_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/hphs_sim)
  install(TARGETS hphs_sim_core LIBRARY DESTINATION ${HPHS_PYTHON_INSTALL_DIR}/hphs_sim)
  list(TRANSFORM HPHS_PYTHON_SOURCES PREPEND python/hphs_sim/)
  install(FILES ${HPHS_PYTHON_SOURCES} DESTINATION ${HPHS_PYTHON_INSTALL_DIR}/hphs_sim)
endif()
install(EXPORT hphs_simTargets NAMESPACE hphs_sim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hphs_sim)
configure_package_config_file(cmake/hphs_simConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/hphs_simConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hphs_sim PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hphs_simConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hphs_simConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/hphs_simConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hphs_sim)

if(HPHS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
