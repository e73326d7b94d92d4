cmake_minimum_required(VERSION 3.25)
project(lockplan VERSION 0.1.0 LANGUAGES C CXX)

# Build layout: one library per module, dependencies one way
# (model <- stiffness <- planner <- CLI). Sources are globbed per module so
# adding a file never needs an edit here; re-run cmake after adding one
# (CONFIGURE_DEPENDS does it automatically).
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TDCR_BUILD_BENCH "Build the benchmarks in tests/bench" OFF)
option(TDCR_BUILD_TESTS "Build the tests" ON)

find_package(PkgConfig REQUIRED)
find_package(GSL REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(JANSSON REQUIRED IMPORTED_TARGET jansson)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

set(TDCR_C_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wvla -Wdouble-promotion
    -Wstrict-prototypes -Wmissing-prototypes -Werror)
set(TDCR_CXX_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wvla -Wdouble-promotion -Werror)

function(tdcr_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:C>:${TDCR_C_WARNINGS}>
    $<$<COMPILE_LANGUAGE:CXX>:${TDCR_CXX_WARNINGS}>)
endfunction()

# ---- model
file(GLOB TDCR_MODEL_SRC CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/model/*.c)
add_library(tdcr_model STATIC ${TDCR_MODEL_SRC})
target_include_directories(tdcr_model PUBLIC ${CMAKE_SOURCE_DIR}/model)
target_link_libraries(tdcr_model PRIVATE GSL::gsl PkgConfig::YAML PUBLIC m)
tdcr_warnings(tdcr_model)

# ---- stiffness
file(GLOB TDCR_STIFFNESS_SRC CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/stiffness/*.c)
if(TDCR_STIFFNESS_SRC)
  add_library(tdcr_stiffness STATIC ${TDCR_STIFFNESS_SRC})
  target_include_directories(tdcr_stiffness PUBLIC ${CMAKE_SOURCE_DIR}/stiffness)
  target_link_libraries(tdcr_stiffness PUBLIC tdcr_model PRIVATE GSL::gsl PkgConfig::CAIRO)
  tdcr_warnings(tdcr_stiffness)
  set(TDCR_HAVE_STIFFNESS ON)
endif()

# ---- planner
file(GLOB TDCR_PLANNER_SRC CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/planner/*.c
     ${CMAKE_SOURCE_DIR}/planner/*.cpp)
if(TDCR_PLANNER_SRC)
  find_package(NLopt CONFIG REQUIRED)
  # Debian's omplConfig.cmake lists boost .so files that libompl-dev does not
  # install (libompl.so links them itself at run time): keep only the
  # entries that exist, and OMPL's headers need Eigen's include path.
  find_package(ompl CONFIG REQUIRED)
  set(TDCR_OMPL_LIBS "")
  foreach(lib ${OMPL_LIBRARIES})
    if(EXISTS "${lib}")
      list(APPEND TDCR_OMPL_LIBS "${lib}")
    endif()
  endforeach()
  add_library(tdcr_planner STATIC ${TDCR_PLANNER_SRC})
  target_include_directories(tdcr_planner PUBLIC ${CMAKE_SOURCE_DIR}/planner)
  target_include_directories(tdcr_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(tdcr_planner PUBLIC tdcr_stiffness PRIVATE NLopt::nlopt ${TDCR_OMPL_LIBS})
  tdcr_warnings(tdcr_planner)
  set(TDCR_HAVE_PLANNER ON)
endif()

# ---- command-line program
file(GLOB TDCR_CLI_SRC CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/planner/cli/*.c)
add_executable(lockplan ${TDCR_CLI_SRC})
target_link_libraries(lockplan PRIVATE tdcr_model PkgConfig::JANSSON GSL::gsl)
if(TDCR_HAVE_STIFFNESS)
  target_link_libraries(lockplan PRIVATE tdcr_stiffness)
  target_compile_definitions(lockplan PRIVATE TDCR_HAVE_STIFFNESS=1)
endif()
if(TDCR_HAVE_PLANNER)
  target_link_libraries(lockplan PRIVATE tdcr_planner)
  target_compile_definitions(lockplan PRIVATE TDCR_HAVE_PLANNER=1)
endif()
tdcr_warnings(lockplan)

# ---- examples (public headers only)
file(GLOB TDCR_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*.c)
foreach(src ${TDCR_EXAMPLES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(example_${name} ${src})
  target_link_libraries(example_${name} PRIVATE tdcr_model GSL::gsl)
  if(TDCR_HAVE_STIFFNESS)
    target_link_libraries(example_${name} PRIVATE tdcr_stiffness)
  endif()
  tdcr_warnings(example_${name})
endforeach()

# ---- tests: every tests/<module>/test_*.c is one executable, labelled with
# its module. A test whose name contains "hard" also gets the label "hard".
# No test depends on the machine's speed (budgets are counts of solves or
# checks); each has a TIMEOUT only so that a hang fails instead of blocking
# CI: about 20 times the longest run of the sanitizer build.
set(TDCR_TEST_TIMEOUT 600 CACHE STRING "ctest TIMEOUT of each test, s")
set(TDCR_HARD_TEST_TIMEOUT 3000 CACHE STRING "ctest TIMEOUT of each hard test, s")
if(TDCR_BUILD_TESTS)
  enable_testing()
  foreach(module model stiffness planner)
    file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${module}/test_*.c)
    foreach(src ${tests})
      get_filename_component(name ${src} NAME_WE)
      add_executable(${module}_${name} ${src})
      target_include_directories(${module}_${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
      target_link_libraries(${module}_${name} PRIVATE tdcr_model GSL::gsl)
      if(TDCR_HAVE_STIFFNESS)
        target_link_libraries(${module}_${name} PRIVATE tdcr_stiffness)
      endif()
      if(TDCR_HAVE_PLANNER)
        target_link_libraries(${module}_${name} PRIVATE tdcr_planner)
      endif()
      tdcr_warnings(${module}_${name})
      add_test(NAME ${module}_${name} COMMAND ${module}_${name})
      set(labels ${module})
      set(timeout ${TDCR_TEST_TIMEOUT})
      if(name MATCHES "hard")
        list(APPEND labels hard)
        set(timeout ${TDCR_HARD_TEST_TIMEOUT})
      endif()
      set_tests_properties(${module}_${name} PROPERTIES LABELS "${labels}" TIMEOUT ${timeout}
        ENVIRONMENT "TDCR_SOURCE_DIR=${CMAKE_SOURCE_DIR};TDCR_LOCKPLAN=$<TARGET_FILE:lockplan>")
    endforeach()
  endforeach()
  # CLI tests are shell scripts driving the real program.
  file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/planner/cli_*.sh)
  foreach(src ${cli_tests})
    get_filename_component(name ${src} NAME_WE)
    add_test(NAME planner_${name} COMMAND bash ${src} $<TARGET_FILE:lockplan> ${CMAKE_SOURCE_DIR})
    set_tests_properties(planner_${name} PROPERTIES LABELS "planner;cli" TIMEOUT ${TDCR_TEST_TIMEOUT})
  endforeach()
endif()

# ---- benchmarks (never run by ctest)
if(TDCR_BUILD_BENCH)
  file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/bench/*.c)
  foreach(src ${benches})
    get_filename_component(name ${src} NAME_WE)
    add_executable(bench_${name} ${src})
    target_link_libraries(bench_${name} PRIVATE tdcr_model GSL::gsl)
    if(TDCR_HAVE_STIFFNESS)
      target_link_libraries(bench_${name} PRIVATE tdcr_stiffness)
    endif()
    if(TDCR_HAVE_PLANNER)
      target_link_libraries(bench_${name} PRIVATE tdcr_planner)
    endif()
    tdcr_warnings(bench_${name})
  endforeach()
endif()
