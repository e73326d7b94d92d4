cmake_minimum_required(VERSION 3.25)
project(lockplan VERSION 0.1.0 LANGUAGES C CXX)

# Build layout (docs/layout.md): one library per folder, dependencies one way
#   model <- stiffness <- planner/paths <- planner/search <- planner/study
#   model <- planner/calibrate;  draw on search, paths, calibrate, stiffness;
#   bindings (ffi) on search and calibrate; the CLI (planner/cli) on all.
#
# Adding a library: one call of tdcr_add_library (defined below), e.g.
#
#   tdcr_add_library(draw
#     SOURCES ${TDCR_DRAW_SRC}
#     HEADERS ${PROJECT_SOURCE_DIR}/planner/draw/tdcr_draw.h
#     INCLUDE_DIR ${PROJECT_SOURCE_DIR}/planner/draw
#     DEPS planner                      # other tdcr_add_library names (public)
#     PRIVATE_DEPS PkgConfig::CAIRO)    # third-party, private
#
# It builds the sources once (position-independent objects) into
#   tdcr_<name>         static library (what tests and in-tree programs link;
#                       internal cross-file helpers are reachable)
#   tdcr_<name>_shared  shared library libtdcr_<name>.so.<SOVERSION>, exporting
#                       only tdcr_* symbols (cmake/lockplan.map)
# with aliases lockplan::<name> (shared) and lockplan::<name>_static, installs
# both, their headers under include/lockplan/, and exports them for
# find_package(lockplan) (cmake/lockplanConfig.cmake.in). Options
# NO_STATIC / NO_SHARED build one kind only. Sources are globbed per module,
# so adding a file needs no edit here (CONFIGURE_DEPENDS re-runs cmake).
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TDCR_BUILD_BENCH "Build the benchmarks in tests/bench" OFF)
option(TDCR_BUILD_TESTS "Build the tests" ON)
option(LOCKPLAN_WERROR "Treat warnings as errors (on for the project's CI; packagers may turn it off)" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ABI: every 0.x minor release may break it, so the SONAME carries major.minor.
set(LOCKPLAN_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set(LOCKPLAN_INCLUDE_INSTALL_DIR ${CMAKE_INSTALL_INCLUDEDIR}/lockplan)
set(LOCKPLAN_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/lockplan)
set(LOCKPLAN_CONFIGS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/lockplan/configs)
set(LOCKPLAN_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where make install puts the lockplan Python package (relative to the prefix)")
set(LOCKPLAN_GENERATED_INCLUDE ${PROJECT_BINARY_DIR}/include)

find_package(PkgConfig REQUIRED)
find_package(GSL REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(NLopt CONFIG REQUIRED)
# Debian's omplConfig.cmake lists boost .so files that libompl-dev does not
# install (libompl.so links them itself at run time): keep only the entries
# that exist, and OMPL's headers need Eigen's include path.
find_package(ompl CONFIG REQUIRED)
set(TDCR_OMPL_LIBS "")
foreach(lib ${OMPL_LIBRARIES})
  if(EXISTS "${lib}")
    list(APPEND TDCR_OMPL_LIBS "${lib}")
  endif()
endforeach()

set(TDCR_C_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wvla -Wdouble-promotion
    -Wstrict-prototypes -Wmissing-prototypes)
set(TDCR_CXX_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wvla -Wdouble-promotion)
if(LOCKPLAN_WERROR)
  list(APPEND TDCR_C_WARNINGS -Werror)
  list(APPEND TDCR_CXX_WARNINGS -Werror)
endif()

function(tdcr_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:C>:${TDCR_C_WARNINGS}>
    $<$<COMPILE_LANGUAGE:CXX>:${TDCR_CXX_WARNINGS}>)
endfunction()

# tdcr_add_library(<name> SOURCES ... [HEADERS ...] [INCLUDE_DIR dir]
#                  [DEPS <tdcr names>...] [PRIVATE_DEPS <targets>...]
#                  [SYSTEM_INCLUDES dirs...] [NO_STATIC] [NO_SHARED])
# See the top of this file.
function(tdcr_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 A "NO_STATIC;NO_SHARED" "INCLUDE_DIR"
                        "SOURCES;HEADERS;DEPS;PRIVATE_DEPS;SYSTEM_INCLUDES")
  set(obj tdcr_${name}_obj)
  add_library(${obj} OBJECT ${A_SOURCES})
  set_target_properties(${obj} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${obj} PUBLIC $<BUILD_INTERFACE:${A_INCLUDE_DIR}>
                             $<BUILD_INTERFACE:${LOCKPLAN_GENERATED_INCLUDE}>)
  if(A_SYSTEM_INCLUDES)
    target_include_directories(${obj} SYSTEM PRIVATE ${A_SYSTEM_INCLUDES})
  endif()
  foreach(dep ${A_DEPS})
    target_link_libraries(${obj} PUBLIC tdcr_${dep}_obj)
  endforeach()
  target_link_libraries(${obj} PRIVATE ${A_PRIVATE_DEPS})
  tdcr_warnings(${obj})

  set(kinds "")
  if(NOT A_NO_STATIC)
    list(APPEND kinds static)
  endif()
  if(NOT A_NO_SHARED)
    list(APPEND kinds shared)
  endif()
  foreach(kind ${kinds})
    if(kind STREQUAL "static")
      set(t tdcr_${name})
      add_library(${t} STATIC $<TARGET_OBJECTS:${obj}>)
      set(export_name ${name}_static)
      set(export_set lockplanStaticTargets)
      set(dep_suffix "")
    else()
      set(t tdcr_${name}_shared)
      add_library(${t} SHARED $<TARGET_OBJECTS:${obj}>)
      set_target_properties(${t} PROPERTIES VERSION ${PROJECT_VERSION}
        SOVERSION ${LOCKPLAN_SOVERSION} INSTALL_RPATH "$ORIGIN")
      target_link_options(${t} PRIVATE
        "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/lockplan.map")
      set_property(TARGET ${t} APPEND PROPERTY LINK_DEPENDS
                   ${PROJECT_SOURCE_DIR}/cmake/lockplan.map)
      set(export_name ${name})
      set(export_set lockplanTargets)
      set(dep_suffix _shared)
    endif()
    set_target_properties(${t} PROPERTIES OUTPUT_NAME tdcr_${name} EXPORT_NAME ${export_name})
    target_include_directories(${t} PUBLIC $<BUILD_INTERFACE:${A_INCLUDE_DIR}>
      $<BUILD_INTERFACE:${LOCKPLAN_GENERATED_INCLUDE}>
      $<INSTALL_INTERFACE:${LOCKPLAN_INCLUDE_INSTALL_DIR}>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    foreach(dep ${A_DEPS})
      target_link_libraries(${t} PUBLIC tdcr_${dep}${dep_suffix})
    endforeach()
    target_link_libraries(${t} PRIVATE ${A_PRIVATE_DEPS} PUBLIC m)
    add_library(lockplan::${export_name} ALIAS ${t})
    install(TARGETS ${t} EXPORT ${export_set}
      ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
      LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
      RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endforeach()
  install(FILES ${A_HEADERS} DESTINATION ${LOCKPLAN_INCLUDE_INSTALL_DIR})
endfunction()

# ---- generated version header (project(VERSION) is the only source)
configure_file(${PROJECT_SOURCE_DIR}/model/tdcr_version.h.in
               ${LOCKPLAN_GENERATED_INCLUDE}/tdcr_version.h @ONLY)

# ---- model: robots, sequences, the YAML reading layer, the static models
file(GLOB TDCR_MODEL_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/model/*.c)
tdcr_add_library(model
  SOURCES ${TDCR_MODEL_SRC}
  HEADERS ${PROJECT_SOURCE_DIR}/model/tdcr_model.h ${PROJECT_SOURCE_DIR}/model/tdcr_yaml.h
          ${PROJECT_SOURCE_DIR}/model/tdcr_math.h ${PROJECT_SOURCE_DIR}/model/tdcr_clock.h
          ${LOCKPLAN_GENERATED_INCLUDE}/tdcr_version.h
  INCLUDE_DIR ${PROJECT_SOURCE_DIR}/model
  PRIVATE_DEPS GSL::gsl PkgConfig::YAML)

# ---- cosserat: a static Cosserat-rod model of the same robot (model/cosserat/)
file(GLOB TDCR_COSSERAT_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/model/cosserat/*.c)
tdcr_add_library(cosserat
  SOURCES ${TDCR_COSSERAT_SRC}
  HEADERS ${PROJECT_SOURCE_DIR}/model/cosserat/tdcr_cosserat.h
  INCLUDE_DIR ${PROJECT_SOURCE_DIR}/model/cosserat
  DEPS model
  PRIVATE_DEPS GSL::gsl)

# ---- stiffness: compliance, CMI, strategies, sweeps (no cairo: charts are draw's)
file(GLOB TDCR_STIFFNESS_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/stiffness/*.c)
tdcr_add_library(stiffness
  SOURCES ${TDCR_STIFFNESS_SRC}
  HEADERS ${PROJECT_SOURCE_DIR}/stiffness/tdcr_stiffness.h
  INCLUDE_DIR ${PROJECT_SOURCE_DIR}/stiffness
  DEPS model
  PRIVATE_DEPS GSL::gsl)

# ---- planner/paths: scenes, obstacles, the OMPL bridge, transitions, path checks
file(GLOB TDCR_PATHS_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/planner/paths/*.c
     ${PROJECT_SOURCE_DIR}/planner/paths/*.cpp)
tdcr_add_library(paths
  SOURCES ${TDCR_PATHS_SRC}
  HEADERS ${PROJECT_SOURCE_DIR}/planner/paths/tdcr_paths.h
  INCLUDE_DIR ${PROJECT_SOURCE_DIR}/planner/paths
  DEPS model
  PRIVATE_DEPS ${TDCR_OMPL_LIBS}
  SYSTEM_INCLUDES ${OMPL_INCLUDE_DIRS})

# ---- planner/search: goals, lock-sequence structures, surrogate, refinement (NLopt)
file(GLOB TDCR_PLANNER_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/planner/search/*.c)
tdcr_add_library(planner
  SOURCES ${TDCR_PLANNER_SRC}
  HEADERS ${PROJECT_SOURCE_DIR}/planner/search/tdcr_planner.h
  INCLUDE_DIR ${PROJECT_SOURCE_DIR}/planner/search
  DEPS paths stiffness
  PRIVATE_DEPS NLopt::nlopt)

# ---- planner/calibrate: measurements, fits (GSL, NLopt), synthetic readings
file(GLOB TDCR_CALIBRATE_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/planner/calibrate/*.c)
tdcr_add_library(calibrate
  SOURCES ${TDCR_CALIBRATE_SRC}
  HEADERS ${PROJECT_SOURCE_DIR}/planner/calibrate/tdcr_calibrate.h
  INCLUDE_DIR ${PROJECT_SOURCE_DIR}/planner/calibrate
  DEPS model
  PRIVATE_DEPS GSL::gsl NLopt::nlopt)

# ---- planner/study: designs x targets x objectives on threads
find_package(Threads REQUIRED)
file(GLOB TDCR_STUDY_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/planner/study/*.c)
tdcr_add_library(study
  SOURCES ${TDCR_STUDY_SRC}
  HEADERS ${PROJECT_SOURCE_DIR}/planner/study/tdcr_study.h
  INCLUDE_DIR ${PROJECT_SOURCE_DIR}/planner/study
  DEPS planner
  PRIVATE_DEPS Threads::Threads)

# ---- planner/draw: every picture (shapes, paths, measurements, charts):
# PNG with cairo, SVG and a self-contained HTML view whose viewer script
# (planner/draw/viewer.js) is embedded as a C string generated here. Only
# this library links cairo.
set(TDCR_VIEWER_JS ${PROJECT_SOURCE_DIR}/planner/draw/viewer.js)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TDCR_VIEWER_JS})
file(READ ${TDCR_VIEWER_JS} TDCR_VIEWER_HEX HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," TDCR_VIEWER_HEX "${TDCR_VIEWER_HEX}")
file(WRITE ${PROJECT_BINARY_DIR}/generated/viewer_js.h.tmp
     "/* generated by CMake from planner/draw/viewer.js */\n"
     "static const char tdcr_viewer_js[] = {${TDCR_VIEWER_HEX} 0};\n")
file(COPY_FILE ${PROJECT_BINARY_DIR}/generated/viewer_js.h.tmp
     ${PROJECT_BINARY_DIR}/generated/viewer_js.h ONLY_IF_DIFFERENT)
find_package(ZLIB REQUIRED)
file(GLOB TDCR_DRAW_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/planner/draw/*.c)
tdcr_add_library(draw
  SOURCES ${TDCR_DRAW_SRC}
  HEADERS ${PROJECT_SOURCE_DIR}/planner/draw/tdcr_draw.h
  INCLUDE_DIR ${PROJECT_SOURCE_DIR}/planner/draw
  DEPS planner calibrate
  PRIVATE_DEPS PkgConfig::CAIRO ZLIB::ZLIB)
target_include_directories(tdcr_draw_obj PRIVATE ${PROJECT_BINARY_DIR}/generated)

# ---- planner/bindings: the flat FFI for ctypes/cffi (the Python package uses it)
file(GLOB TDCR_FFI_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/planner/bindings/ffi/*.c)
tdcr_add_library(ffi
  SOURCES ${TDCR_FFI_SRC}
  HEADERS ${PROJECT_SOURCE_DIR}/planner/bindings/ffi/tdcr_ffi.h
  INCLUDE_DIR ${PROJECT_SOURCE_DIR}/planner/bindings/ffi
  DEPS planner calibrate
  NO_STATIC)

# ---- lockplan::lockplan: everything but draw and ffi
add_library(tdcr_all INTERFACE)
set_target_properties(tdcr_all PROPERTIES EXPORT_NAME lockplan)
target_link_libraries(tdcr_all INTERFACE tdcr_model_shared tdcr_stiffness_shared
                      tdcr_paths_shared tdcr_planner_shared tdcr_calibrate_shared
                      tdcr_study_shared)
add_library(lockplan::lockplan ALIAS tdcr_all)
install(TARGETS tdcr_all EXPORT lockplanTargets)

# ---- command-line program (links the shared libraries, as an installed one does)
# `lockplan study` across machines (planner/cli/study_mpi.c): an optional
# feature, on when CMake finds MPI (Debian: libopenmpi-dev).
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  option(LOCKPLAN_MPI "lockplan study across MPI ranks" ON)
else()
  option(LOCKPLAN_MPI "lockplan study across MPI ranks" OFF)
endif()
if(LOCKPLAN_MPI AND NOT MPI_C_FOUND)
  message(FATAL_ERROR "LOCKPLAN_MPI=ON but no MPI was found (apt-get install libopenmpi-dev)")
endif()
file(GLOB TDCR_CLI_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/planner/cli/*.c)
if(NOT LOCKPLAN_MPI)
  list(FILTER TDCR_CLI_SRC EXCLUDE REGEX "study_mpi\\.c$")
endif()
# `lockplan serve` (planner/serve/, docs/serve.md): HTTP on libmicrohttpd,
# compiled into the program (it is the CLI's writers answering over HTTP)
pkg_check_modules(MICROHTTPD REQUIRED IMPORTED_TARGET libmicrohttpd)
file(GLOB TDCR_SERVE_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/planner/serve/*.c)
add_executable(lockplan ${TDCR_CLI_SRC} ${TDCR_SERVE_SRC})
target_include_directories(lockplan PRIVATE ${PROJECT_SOURCE_DIR}/planner/cli)
set(TDCR_SERVE_PAGE ${PROJECT_SOURCE_DIR}/planner/serve/page.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TDCR_SERVE_PAGE})
file(READ ${TDCR_SERVE_PAGE} TDCR_SERVE_PAGE_HEX HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," TDCR_SERVE_PAGE_HEX "${TDCR_SERVE_PAGE_HEX}")
file(WRITE ${PROJECT_BINARY_DIR}/generated/serve_page.h.tmp
     "/* generated by CMake from planner/serve/page.html */\n"
     "static const char serve_page_bytes[] = {${TDCR_SERVE_PAGE_HEX} 0};\n")
file(COPY_FILE ${PROJECT_BINARY_DIR}/generated/serve_page.h.tmp
     ${PROJECT_BINARY_DIR}/generated/serve_page.h ONLY_IF_DIFFERENT)
target_include_directories(lockplan PRIVATE ${PROJECT_BINARY_DIR}/generated)
find_package(Threads REQUIRED)
if(LOCKPLAN_MPI)
  target_link_libraries(lockplan PRIVATE MPI::MPI_C)
  target_compile_definitions(lockplan PRIVATE LOCKPLAN_HAVE_MPI=1)
endif()
target_link_libraries(lockplan PRIVATE lockplan::lockplan lockplan::draw lockplan::cosserat
                      PkgConfig::JANSSON GSL::gsl PkgConfig::MICROHTTPD Threads::Threads)
set_target_properties(lockplan PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
tdcr_warnings(lockplan)
install(TARGETS lockplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# ---- man page and bash completion: written by the program from its command
# tables (planner/cli/cli_man.c, the source of --help and of the parser too)
# into share/ of the build tree at every build of it, and installed
set(LOCKPLAN_MAN ${PROJECT_BINARY_DIR}/share/man/man1/lockplan.1)
set(LOCKPLAN_COMPLETION ${PROJECT_BINARY_DIR}/share/bash-completion/completions/lockplan)
add_custom_command(OUTPUT ${LOCKPLAN_MAN} ${LOCKPLAN_COMPLETION}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/share/man/man1
          ${PROJECT_BINARY_DIR}/share/bash-completion/completions
  COMMAND lockplan --dump-man ${LOCKPLAN_MAN} ${CMAKE_INSTALL_FULL_DATADIR}
  COMMAND lockplan --dump-completion ${LOCKPLAN_COMPLETION}
  DEPENDS lockplan
  COMMENT "lockplan(1) and its bash completion, from the command tables"
  VERBATIM)
add_custom_target(lockplan_docs ALL DEPENDS ${LOCKPLAN_MAN} ${LOCKPLAN_COMPLETION})
install(FILES ${LOCKPLAN_MAN} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${LOCKPLAN_COMPLETION}
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

# ---- package files: CMake config, pkg-config, shipped configs and examples
install(EXPORT lockplanTargets NAMESPACE lockplan:: DESTINATION ${LOCKPLAN_CMAKE_INSTALL_DIR})
install(EXPORT lockplanStaticTargets NAMESPACE lockplan:: DESTINATION ${LOCKPLAN_CMAKE_INSTALL_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/lockplanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/lockplanConfig.cmake INSTALL_DESTINATION ${LOCKPLAN_CMAKE_INSTALL_DIR}
  PATH_VARS LOCKPLAN_CONFIGS_INSTALL_DIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/lockplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/lockplanConfig.cmake
        ${PROJECT_BINARY_DIR}/lockplanConfigVersion.cmake
        DESTINATION ${LOCKPLAN_CMAKE_INSTALL_DIR})
# static linking needs the private libraries the .pc cannot name by module
set(LOCKPLAN_PC_LIBS_PRIVATE "-lompl -lstdc++")
file(RELATIVE_PATH LOCKPLAN_PC_PREFIX_REL /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/lockplan.pc.in
               ${PROJECT_BINARY_DIR}/lockplan.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/lockplan.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${LOCKPLAN_CONFIGS_INSTALL_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/examples/CMakeLists.txt ${PROJECT_SOURCE_DIR}/examples/solve_sequence.c
        DESTINATION ${CMAKE_INSTALL_DATADIR}/lockplan/examples)

# ---- examples (public headers only): the same CMakeLists.txt an outside
# project uses with find_package(lockplan); here the targets already exist.
add_subdirectory(examples)

# ---- Python package (planner/bindings/python/lockplan): a copy in the build tree
# that finds the build's libraries, and the installed one
include(${PROJECT_SOURCE_DIR}/cmake/python.cmake)

# ---- tests: tests/ mirrors the source tree; every test_*.c in a folder is
# one executable that links only the library of the source folder it
# mirrors (tests/planner/search/ -> tdcr_planner, ...), so a wrong include
# fails to compile. Named <folder>_<file> (planner_search_test_plan) and
# labelled with the folder's parts (ctest -L search). A test whose name
# contains "hard" also gets the label "hard". No test depends on the
# machine's speed (budgets are counts of solves or checks); each has a
# TIMEOUT only so that a hang fails instead of blocking CI: about 20 times
# the longest run of the sanitizer build.
set(TDCR_TEST_TIMEOUT 600 CACHE STRING "ctest TIMEOUT of each test, s")
set(TDCR_HARD_TEST_TIMEOUT 3000 CACHE STRING "ctest TIMEOUT of each hard test, s")
# test folder -> the library it tests
set(TDCR_TEST_LIBS
  model tdcr_model
  model/cosserat tdcr_cosserat
  stiffness tdcr_stiffness
  planner/paths tdcr_paths
  planner/search tdcr_planner
  planner/calibrate tdcr_calibrate
  planner/study tdcr_study
  planner/draw tdcr_draw)
if(TDCR_BUILD_TESTS)
  enable_testing()
  list(LENGTH TDCR_TEST_LIBS n_pairs)
  math(EXPR last "${n_pairs} - 1")
  foreach(k RANGE 0 ${last} 2)
    math(EXPR k1 "${k} + 1")
    list(GET TDCR_TEST_LIBS ${k} folder)
    list(GET TDCR_TEST_LIBS ${k1} lib)
    string(REPLACE "/" "_" prefix ${folder})
    string(REPLACE "/" ";" labels_base ${folder})
    file(GLOB tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/${folder}/test_*.c)
    foreach(src ${tests})
      get_filename_component(name ${src} NAME_WE)
      set(t ${prefix}_${name})
      add_executable(${t} ${src})
      target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
      target_link_libraries(${t} PRIVATE ${lib} GSL::gsl)
      if(folder STREQUAL "planner/draw")
        # the pictures' tests read the PNGs back with cairo, draw's own dependency
        target_link_libraries(${t} PRIVATE PkgConfig::CAIRO)
      endif()
      tdcr_warnings(${t})
      add_test(NAME ${t} COMMAND ${t})
      set(labels ${labels_base})
      set(timeout ${TDCR_TEST_TIMEOUT})
      if(name MATCHES "hard")
        list(APPEND labels hard)
        set(timeout ${TDCR_HARD_TEST_TIMEOUT})
      endif()
      set_tests_properties(${t} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout}
        ENVIRONMENT "TDCR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    endforeach()
  endforeach()
  # CLI tests (tests/planner/cli) are shell scripts driving the real program.
  file(GLOB cli_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/planner/cli/cli_*.sh)
  foreach(src ${cli_tests})
    get_filename_component(name ${src} NAME_WE)
    add_test(NAME planner_cli_${name} COMMAND bash ${src} $<TARGET_FILE:lockplan> ${PROJECT_SOURCE_DIR})
    set_tests_properties(planner_cli_${name} PROPERTIES LABELS "planner;cli" TIMEOUT ${TDCR_TEST_TIMEOUT})
  endforeach()
  # lockplan serve (tests/planner/serve/*.py, python3 stdlib; loopback only)
  file(GLOB serve_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/planner/serve/serve_*.py)
  list(FILTER serve_tests EXCLUDE REGEX "serve_util\\.py$")
  foreach(src ${serve_tests})
    get_filename_component(name ${src} NAME_WE)
    add_test(NAME planner_${name} COMMAND python3 ${src} $<TARGET_FILE:lockplan> ${PROJECT_SOURCE_DIR})
    set_tests_properties(planner_${name} PROPERTIES LABELS "planner;serve" TIMEOUT ${TDCR_TEST_TIMEOUT}
                         ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  # The CLI's JSON writer against jansson (built from the CLI's sources).
  add_executable(planner_cli_json_check ${PROJECT_SOURCE_DIR}/tests/planner/cli/cli_json_check.c
                 ${PROJECT_SOURCE_DIR}/planner/cli/json_write.c
                 ${PROJECT_SOURCE_DIR}/planner/cli/numfmt.c
                 ${PROJECT_SOURCE_DIR}/planner/cli/json_util.c)
  target_include_directories(planner_cli_json_check PRIVATE ${PROJECT_SOURCE_DIR}/tests
                             ${PROJECT_SOURCE_DIR}/planner/cli)
  target_link_libraries(planner_cli_json_check PRIVATE tdcr_draw tdcr_study tdcr_cosserat PkgConfig::JANSSON)
  tdcr_warnings(planner_cli_json_check)
  add_test(NAME planner_cli_json_check COMMAND planner_cli_json_check)
  set_tests_properties(planner_cli_json_check PROPERTIES LABELS "planner;cli"
                       TIMEOUT ${TDCR_TEST_TIMEOUT})
  # cli_shortest's exact digits against the snprintf search it replaced
  add_executable(planner_cli_numfmt_check ${PROJECT_SOURCE_DIR}/tests/planner/cli/cli_numfmt_check.c
                 ${PROJECT_SOURCE_DIR}/planner/cli/numfmt.c)
  target_include_directories(planner_cli_numfmt_check PRIVATE ${PROJECT_SOURCE_DIR}/tests
                             ${PROJECT_SOURCE_DIR}/planner/cli)
  target_link_libraries(planner_cli_numfmt_check PRIVATE tdcr_draw tdcr_study tdcr_cosserat PkgConfig::JANSSON m)
  tdcr_warnings(planner_cli_numfmt_check)
  add_test(NAME planner_cli_numfmt_check COMMAND planner_cli_numfmt_check)
  set_tests_properties(planner_cli_numfmt_check PROPERTIES LABELS "planner;cli"
                       TIMEOUT ${TDCR_TEST_TIMEOUT})
  # Installing to a temporary prefix, then building examples/ there as an
  # outside project (find_package and pkg-config) and running one.
  add_test(NAME package_install COMMAND bash ${PROJECT_SOURCE_DIR}/tests/package/install_test.sh
           ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} "${CMAKE_C_FLAGS}")
  set_tests_properties(package_install PROPERTIES LABELS "package" RUN_SERIAL ON)
  # No call cycle between source files (tests/package/no_cycles.py reads the
  # build's object files); after the build, so every object is there.
  add_test(NAME package_no_cycles
           COMMAND ${LOCKPLAN_PYTHON} ${PROJECT_SOURCE_DIR}/tests/package/no_cycles.py
                   ${PROJECT_BINARY_DIR})
  set_tests_properties(package_no_cycles PROPERTIES LABELS "package" TIMEOUT 120)
  # The fuzz target over every input file kind (tests/fuzz, issue 23): its
  # deterministic driver runs 2000 mutated configs/ files under ctest (under
  # ASan/UBSan in the debug preset); with clang, a libFuzzer binary too
  # (fuzz_inputs_libfuzzer, built only when the compiler is clang).
  add_executable(fuzz_inputs ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_inputs.c
                 ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_driver.c)
  target_link_libraries(fuzz_inputs PRIVATE tdcr_study tdcr_calibrate)
  tdcr_warnings(fuzz_inputs)
  add_test(NAME fuzz_inputs COMMAND fuzz_inputs 2000 1)
  set_tests_properties(fuzz_inputs PROPERTIES LABELS "fuzz" TIMEOUT ${TDCR_HARD_TEST_TIMEOUT}
    ENVIRONMENT "TDCR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(CMAKE_C_COMPILER_ID MATCHES "Clang")
    add_executable(fuzz_inputs_libfuzzer ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_inputs.c)
    target_compile_options(fuzz_inputs_libfuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_inputs_libfuzzer PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_inputs_libfuzzer PRIVATE tdcr_study tdcr_calibrate)
  endif()
  tdcr_python_tests()
  # The docs' commands (tests/docs/run_doc_blocks.py, docs/layout.md "Docs that
  # are tested"): every `sh doctest`, `python doctest` and `c doctest` block of
  # README.md and docs/*.md, run against this build (its lockplan, its Python
  # package, and an install of it into a temporary prefix). Paste inside
  # `if(TDCR_BUILD_TESTS)`, after tdcr_python_tests(). Not in a sanitizer build:
  # the C programs and python3 would load ASan-instrumented libraries without
  # the ASan runtime first (the same reason as the Python tests).
  if(NOT CMAKE_C_FLAGS MATCHES "sanitize")
    add_test(NAME docs_doc_blocks
             COMMAND ${LOCKPLAN_PYTHON} ${PROJECT_SOURCE_DIR}/tests/docs/run_doc_blocks.py
                     --build ${PROJECT_BINARY_DIR} --source ${PROJECT_SOURCE_DIR})
    set_tests_properties(docs_doc_blocks PROPERTIES LABELS "docs" TIMEOUT ${TDCR_TEST_TIMEOUT})
  endif()
endif()

# ---- benchmarks (never run by ctest)
if(TDCR_BUILD_BENCH)
  file(GLOB benches CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/bench/*.c)
  foreach(src ${benches})
    get_filename_component(name ${src} NAME_WE)
    add_executable(bench_${name} ${src})
    target_include_directories(bench_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_link_libraries(bench_${name} PRIVATE tdcr_draw tdcr_study tdcr_cosserat GSL::gsl)
    tdcr_warnings(bench_${name})
  endforeach()
endif()


