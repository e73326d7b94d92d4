# examples/CMakeLists.txt: the C examples, built the way an outside project
# builds against an installed lockplan:
#
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/usr/local
#   cmake --build build-examples
#
# Inside the lockplan build (add_subdirectory) the lockplan:: targets exist
# already and find_package is skipped.
cmake_minimum_required(VERSION 3.25)
project(lockplan_examples LANGUAGES C)

if(NOT TARGET lockplan::lockplan)
  find_package(lockplan 0.1 REQUIRED)
endif()

file(GLOB LOCKPLAN_EXAMPLES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
foreach(src ${LOCKPLAN_EXAMPLES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(example_${name} ${src})
  set_target_properties(example_${name} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  target_link_libraries(example_${name} PRIVATE lockplan::lockplan)
  if(COMMAND tdcr_warnings)
    tdcr_warnings(example_${name})
  endif()
endforeach()
