cmake_minimum_required(VERSION 3.18)
project(qtree VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# every module goes into the shared libqtree too
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)

# tools/sanitize builds build-san/ with these (clang): the unit tests under AddressSanitizer
# and UndefinedBehaviorSanitizer, and the libFuzzer targets of tests/fuzz/
option(QTREE_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QTREE_FUZZ "also build the libFuzzer targets (needs clang)" OFF)
if(QTREE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(QTREE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(mujoco REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(ompl REQUIRED)
find_package(Qhull CONFIG REQUIRED)

# where the build tree finds mjcf/, scenes/ and assets/ (an installed qtree: share/qtree beside
# it; either overridden by QTREE_DATA_DIR)
add_compile_definitions(QTREE_DATA_DIR="${CMAKE_SOURCE_DIR}" QTREE_BUILD_DIR="${CMAKE_BINARY_DIR}")

include_directories(${CMAKE_SOURCE_DIR}/src)

add_library(qtree_common STATIC
  src/common/error.cc
  src/common/files.cc
  src/common/format.cc
  src/common/interrupt.cc
  src/common/json_position.cc
  src/common/relocation_status.cc
  src/common/rng.cc
  src/common/yaml_reader.cc)
target_link_libraries(qtree_common PUBLIC yaml-cpp)

add_library(qtree_scene STATIC
  src/scene/scene_spec.cc
  src/scene/scene_loader.cc
  src/scene/mesh_import.cc
  src/scene/mjcf_composer.cc
  src/scene/perturb.cc
  src/scene/arm_description.cc
  src/scene/scene_generator.cc)

target_link_libraries(qtree_scene PUBLIC qtree_common yaml-cpp tinyxml2::tinyxml2 assimp::assimp Qhull::qhull_r)

add_library(qtree_sim STATIC
  src/sim/world.cc
  src/sim/settle.cc
  src/sim/arm_kinematics.cc
  src/sim/arm_check.cc
  src/sim/width_profile.cc)
target_link_libraries(qtree_sim PUBLIC qtree_scene mujoco::mujoco Eigen3::Eigen)

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED osmesa)
# render without GL (images, PNG, framed cameras): shared by the off-screen renderer and the viewer
add_library(qtree_render_core STATIC src/render/image.cc src/render/png_pool.cc src/render/camera.cc src/render/framing.cc)
target_link_libraries(qtree_render_core PUBLIC qtree_sim qtree_motion PNG::PNG)
add_library(qtree_render STATIC
  src/render/renderer.cc)
target_include_directories(qtree_render PUBLIC ${OSMESA_INCLUDE_DIRS})
target_link_libraries(qtree_render PUBLIC qtree_sim qtree_render_core ${OSMESA_LIBRARIES})

add_library(qtree_control STATIC
  src/control/arm_reach.cc
  src/control/check_memo.cc
  src/control/geometry.cc
  src/control/stpik.cc
  src/control/trajectory.cc
  src/control/tracker.cc)
add_library(qtree_motion STATIC
  src/motion/grasp.cc
  src/motion/cartesian_planner.cc
  src/motion/stages.cc
  src/motion/physics_run.cc
  src/motion/hand.cc
  src/motion/run_world.cc
  src/motion/physics_verdict.cc
  src/motion/physical_stages.cc
  src/motion/relocator.cc)
target_include_directories(qtree_motion PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(qtree_motion PUBLIC qtree_control ${OMPL_LIBRARIES})
target_link_libraries(qtree_control PUBLIC qtree_sim)

add_library(qtree_taskplan STATIC
  src/taskplan/oracle.cc
  src/taskplan/synthetic_oracle.cc
  src/taskplan/qtree.cc
  src/taskplan/exact_solver.cc
  src/taskplan/blocker_knowledge.cc
  src/taskplan/blocker_search.cc
  src/taskplan/lazy_search.cc
  src/taskplan/compare.cc
  src/taskplan/gated_oracle.cc
  src/taskplan/robust_gate.cc
  src/taskplan/tree_dot.cc
  src/taskplan/explain.cc
  src/taskplan/set_count.cc
  src/taskplan/synthetic_generator.cc
  src/taskplan/bench.cc)
target_link_libraries(qtree_taskplan PUBLIC qtree_common nlohmann_json::nlohmann_json Threads::Threads)

add_library(qtree_oracle STATIC
  src/oracle/options_key.cc
  src/oracle/physics_oracle.cc
  src/oracle/record_json.cc
  src/oracle/plan_records.cc)
target_link_libraries(qtree_oracle PUBLIC qtree_motion qtree_taskplan nlohmann_json::nlohmann_json)

add_library(qtree_generate STATIC
  src/generate/solvable_scene.cc)
target_link_libraries(qtree_generate PUBLIC qtree_oracle)

# the public API (src/api): what the executable and the Python module call
# the plan file format (read by the API and by the viewer)
add_library(qtree_plan_file STATIC src/api/plan_file.cc)
target_link_libraries(qtree_plan_file PUBLIC qtree_scene qtree_taskplan nlohmann_json::nlohmann_json)

add_library(qtree_api STATIC
  src/api/options.cc
  src/api/util.cc
  src/api/scene.cc
  src/api/arm.cc
  src/api/problem.cc
  src/api/relocate.cc
  src/api/plan_support.cc
  src/api/plan.cc
  src/api/robust.cc
  src/api/plan_result.cc
  src/api/analyze.cc
  src/api/compare.cc
  src/api/bench.cc
  src/api/fidelity.cc
  src/api/execute.cc
  src/api/export.cc
  src/api/frames.cc
  src/api/render.cc
  src/api/report.cc
  src/api/run.cc)
target_link_libraries(qtree_api PUBLIC qtree_generate qtree_oracle qtree_plan_file qtree_render nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# libqtree.so: every module in one shared library, the one a program links (qtree::qtree)
set(QTREE_MODULES qtree_common qtree_scene qtree_sim qtree_render_core qtree_render qtree_control qtree_motion
  qtree_taskplan qtree_oracle qtree_generate qtree_plan_file qtree_api)
add_library(qtree_shared SHARED src/api/version.cc)
set_target_properties(qtree_shared PROPERTIES OUTPUT_NAME qtree VERSION ${PROJECT_VERSION} SOVERSION 0
  EXPORT_NAME qtree)
set(QTREE_MODULE_FILES)
foreach(m ${QTREE_MODULES})
  list(APPEND QTREE_MODULE_FILES $<TARGET_FILE:${m}>)
endforeach()
# every object of the modules, then the modules again for their own dependencies
target_link_libraries(qtree_shared PRIVATE -Wl,--whole-archive ${QTREE_MODULE_FILES} -Wl,--no-whole-archive
  ${QTREE_MODULES})
target_link_libraries(qtree_shared PUBLIC nlohmann_json::nlohmann_json)
target_include_directories(qtree_shared INTERFACE
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/qtree>)
add_library(qtree::qtree ALIAS qtree_shared)

# the command line: argument parsing and printing over the shared library
add_library(qtree_cli STATIC
  src/cli/commands.cc
  src/cli/plan_commands.cc
  src/cli/scene_commands.cc
  src/cli/render_commands.cc)
target_link_libraries(qtree_cli PUBLIC qtree_shared CLI11::CLI11)
target_include_directories(qtree_cli PUBLIC ${OSMESA_INCLUDE_DIRS})

add_executable(qtree src/cli/main.cc)
target_link_libraries(qtree PRIVATE qtree_cli)
set_target_properties(qtree PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# the interactive viewer (src/view): a process of its own, GLFW's OpenGL and never OSMesa
pkg_check_modules(GLFW glfw3)
if(GLFW_FOUND)
  add_executable(qtree-view src/view/main.cc src/view/viewer.cc)
  target_include_directories(qtree-view PRIVATE ${GLFW_INCLUDE_DIRS})
  target_link_libraries(qtree-view PRIVATE qtree_oracle qtree_plan_file qtree_render_core ${GLFW_LIBRARIES})
  install(TARGETS qtree-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
else()
  message(STATUS "GLFW (libglfw3-dev) not found: qtree view is not built")
endif()

# the Python module (src/python): build/python/qtree, importable with PYTHONPATH=build/python
option(QTREE_PYTHON "build the Python module (pybind11)" ON)
if(QTREE_PYTHON)
  if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(PYTHON_EXECUTABLE /usr/bin/python3)  # Debian's, where python3-numpy and pytest live
  endif()
  find_package(pybind11 CONFIG REQUIRED)
  set(QTREE_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/qtree)
  pybind11_add_module(qtree_python NO_EXTRAS src/python/binding.cc src/python/binding_oracle.cc src/python/binding_scenes.cc
  src/python/binding_plans.cc)  # no LTO: a quick link
  # the commit a result came from (results from mixed builds are never merged silently)
  execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} rev-parse --short=12 HEAD OUTPUT_VARIABLE QTREE_COMMIT
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT QTREE_COMMIT)
    set(QTREE_COMMIT unknown)
  endif()
  target_compile_definitions(qtree_python PRIVATE QTREE_COMMIT="${QTREE_COMMIT}")
  target_link_libraries(qtree_python PRIVATE qtree_shared)
  set_target_properties(qtree_python PROPERTIES OUTPUT_NAME _qtree LIBRARY_OUTPUT_DIRECTORY ${QTREE_PYTHON_DIR}
    INSTALL_RPATH "$ORIGIN/../../..")
  file(GLOB QTREE_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/python/qtree/*.py)
  set(QTREE_PY_COPIES)
  foreach(py ${QTREE_PY_SOURCES})
    get_filename_component(name ${py} NAME)
    add_custom_command(OUTPUT ${QTREE_PYTHON_DIR}/${name} DEPENDS ${py}
      COMMAND ${CMAKE_COMMAND} -E copy_if_different ${py} ${QTREE_PYTHON_DIR}/${name})
    list(APPEND QTREE_PY_COPIES ${QTREE_PYTHON_DIR}/${name})
  endforeach()
  add_custom_target(qtree_python_sources ALL DEPENDS ${QTREE_PY_COPIES})
endif()

# install: the executable, the library with its CMake package, the headers, the Python module
# and the data under share/qtree
install(TARGETS qtree RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS qtree_shared EXPORT qtreeTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT qtreeTargets NAMESPACE qtree:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qtree)
include(CMakePackageConfigHelpers)
configure_package_config_file(${CMAKE_SOURCE_DIR}/tools/qtreeConfig.cmake.in ${CMAKE_BINARY_DIR}/qtreeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qtree)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/qtreeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/qtreeConfig.cmake ${CMAKE_BINARY_DIR}/qtreeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/qtree)
foreach(dir api common taskplan)
  install(DIRECTORY src/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/qtree FILES_MATCHING PATTERN "*.h"
    PATTERN "internal.h" EXCLUDE PATTERN "plan_support.h" EXCLUDE PATTERN "yaml_reader.h" EXCLUDE
    PATTERN "arm.h" EXCLUDE)
endforeach()
set(QTREE_PY_INSTALL lib/python3/dist-packages/qtree)
if(QTREE_PYTHON)
  install(TARGETS qtree_python LIBRARY DESTINATION ${QTREE_PY_INSTALL})
  install(FILES ${QTREE_PY_SOURCES} DESTINATION ${QTREE_PY_INSTALL})
endif()
install(DIRECTORY mjcf assets scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/qtree)
install(FILES tools/plot_bench.py DESTINATION ${CMAKE_INSTALL_DATADIR}/qtree/tools)

# tests: one executable per module, every case registered with ctest and labelled by its tier:
# unit (quick: `tools/test --quick`, and what the sanitized build runs), physics (whole moves and
# chains in MuJoCo, analyses of scenes), cli (the qtree executable run as a user runs it); the
# tests that draw are labelled TIER-render ("unit-render": ctest -L selects by regular
# expression, so -L unit takes them and -L render finds them; OSMesa keeps allocations to the
# end: they run without leak checks).
enable_testing()
include(GoogleTest)
# a test executable links only the module it tests:
#   qtree_test(NAME MODULE SOURCES... [TIER unit|cli] [PHYSICS gtest-pattern:...])
# the cases the PHYSICS patterns name are labelled physics, the others TIER (default unit)
function(qtree_test name module)
  cmake_parse_arguments(T "" "TIER;PHYSICS" "" ${ARGN})
  if(NOT T_TIER)
    set(T_TIER unit)
  endif()
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${module} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  set(env ENVIRONMENT "QTREE_BIN=$<TARGET_FILE:qtree>")
  if(T_PHYSICS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${T_PHYSICS}:*Render*" PROPERTIES ${env} LABELS ${T_TIER})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "*Render*-${T_PHYSICS}" PROPERTIES ${env} LABELS ${T_TIER}-render)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${T_PHYSICS}" PROPERTIES ${env} LABELS physics)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-*Render*" PROPERTIES ${env} LABELS ${T_TIER})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "*Render*" PROPERTIES ${env} LABELS ${T_TIER}-render)
  endif()
endfunction()
qtree_test(common_tests qtree_common tests/common/json_position_test.cc tests/common/yaml_reader_test.cc)
qtree_test(mjcf_tests qtree_sim tests/mjcf/j2s7s300_test.cc tests/mjcf/panda_test.cc)
qtree_test(scene_tests qtree_scene tests/scene/scene_loader_test.cc tests/scene/scene_generator_test.cc
           tests/scene/mjcf_composer_test.cc tests/scene/perturb_test.cc)
qtree_test(sim_tests qtree_sim tests/sim/world_test.cc tests/sim/arm_check_test.cc)
qtree_test(taskplan_tests qtree_taskplan tests/taskplan/synthetic_oracle_test.cc tests/taskplan/qtree_test.cc
  tests/taskplan/oracle_test.cc tests/taskplan/exact_solver_test.cc
  tests/taskplan/blocker_search_test.cc tests/taskplan/set_count_test.cc
  tests/taskplan/synthetic_generator_test.cc tests/taskplan/lazy_search_test.cc
  PHYSICS "*PaperShaped*:*BlockerInformedPolicy*")
qtree_test(control_tests qtree_control tests/control/check_memo_test.cc tests/control/geometry_test.cc
           tests/control/stpik_test.cc PHYSICS "ArmOnly.*")
qtree_test(motion_search_tests qtree_motion tests/motion/relocation_search_test.cc)
qtree_test(motion_tests qtree_motion tests/motion/relocator_test.cc tests/motion/cartesian_planner_test.cc
           tests/motion/physics_run_test.cc tests/motion/run_watch_test.cc
           PHYSICS "*ScenarioChain*:*BlockerSoundness*:Relocator.*:FreeTest*:Workspace.*:*MeshBesideTheTarget*")
qtree_test(render_tests qtree_render tests/render/renderer_test.cc)
qtree_test(generate_tests qtree_generate tests/generate/solvable_scene_test.cc PHYSICS "SolvableScene.*")
qtree_test(oracle_tests qtree_oracle tests/oracle/physics_oracle_test.cc tests/oracle/record_json_test.cc
           PHYSICS "PhysicsOracle.*")
qtree_test(api_tests qtree_api tests/api/render_test.cc tests/api/options_test.cc tests/api/plan_test.cc tests/api/arm_test.cc
           tests/api/fidelity_test.cc tests/api/export_test.cc
           PHYSICS "RenderRecords.ARender*:RenderRecords.Recorded*:RenderAhead.*:FreeTest*:BenchPlot.*:CheckArm.*:PandaPlan.*:UserArm.*:RobustPlan.*:Execute.*:Export.EachMove*")
qtree_test(cli_tests qtree_cli tests/cli/commands_test.cc tests/cli/interrupt_test.cc TIER cli)
target_link_libraries(control_tests PRIVATE qtree_scene)
target_link_libraries(motion_tests PRIVATE qtree_scene)

# benchmarks (run on demand, never part of ctest)
add_executable(qtree_bench_world tests/bench/world_bench.cc)
target_link_libraries(qtree_bench_world PRIVATE qtree_sim benchmark::benchmark)
add_executable(qtree_bench_stpik tests/bench/stpik_bench.cc)
target_link_libraries(qtree_bench_stpik PRIVATE qtree_control benchmark::benchmark)
add_executable(qtree_bench_motion tests/bench/motion_bench.cc)
target_link_libraries(qtree_bench_motion PRIVATE qtree_motion benchmark::benchmark)
add_executable(qtree_bench_workspace tests/bench/workspace_bench.cc)
target_link_libraries(qtree_bench_workspace PRIVATE qtree_motion)
target_include_directories(qtree_bench_workspace PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_executable(qtree_bench_render tests/bench/render_bench.cc)
target_link_libraries(qtree_bench_render PRIVATE qtree_render benchmark::benchmark)
add_executable(qtree_bench_taskplan tests/bench/taskplan_bench.cc)
target_link_libraries(qtree_bench_taskplan PRIVATE qtree_taskplan benchmark::benchmark)

# fuzz targets (QTREE_FUZZ, clang): each reads one input as its kind of file
if(QTREE_FUZZ)
  foreach(target scene_loader synthetic_loader plan_reader oracle_cache mesh_import)
    add_executable(fuzz_${target} tests/fuzz/${target}_fuzz.cc)
    target_link_libraries(fuzz_${target} PRIVATE qtree_api)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
