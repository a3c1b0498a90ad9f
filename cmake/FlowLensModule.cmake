# Helpers shared by every FlowLens module and test.

set(FLOWLENS_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# flowlens_add_module(NAME SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Creates the static library flowlens_<NAME> with public headers in include/flowlens/<NAME>/.
# PUBLIC_DEPS names other FlowLens modules (without prefix) or imported targets used in headers.
function(flowlens_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target flowlens_${name})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(FlowLens::${name} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(${target} PRIVATE ${FLOWLENS_WARNINGS})
  set(public_targets "")
  foreach(dep IN LISTS ARG_PUBLIC_DEPS)
    if(TARGET flowlens_${dep})
      list(APPEND public_targets flowlens_${dep})
    else()
      list(APPEND public_targets ${dep})
    endif()
  endforeach()
  target_link_libraries(${target} PUBLIC ${public_targets} PRIVATE ${ARG_PRIVATE_DEPS})
  set_property(GLOBAL APPEND PROPERTY FLOWLENS_MODULES ${name})
  set_property(GLOBAL PROPERTY FLOWLENS_MODULE_DEPS_${name} "${ARG_PUBLIC_DEPS};${ARG_PRIVATE_DEPS}")
endfunction()

# The modules' layers, lowest first: a module may depend on (and include) modules of lower
# layers only, so the case (pipeline) knows nothing of review, reports, cohorts or QA, and the
# methods know nothing of the case. docs/ARCHITECTURE.md draws the same picture.
set(FLOWLENS_MODULE_LAYERS
  core
  phantom,io,preprocess,cutaway
  analysis,segment,dicom,render
  pipeline
  review
  report
  cohort,qa,pacs)

# Fails the configure step on a forbidden edge: Qt in any module, a dependency or #include of a
# module of the same or a higher layer, and the special rules (core on Eigen, Threads and JSON
# only; render on core and cutaway only, cutaway on core only: the optimiser knows nothing of
# OpenGL).
function(flowlens_check_module_dependencies)
  set(index 0)
  foreach(members ${FLOWLENS_MODULE_LAYERS})
    string(REPLACE "," ";" members "${members}")
    foreach(m IN LISTS members)
      set(layer_of_${m} ${index})
    endforeach()
    math(EXPR index "${index} + 1")
  endforeach()
  get_property(modules GLOBAL PROPERTY FLOWLENS_MODULES)
  foreach(m IN LISTS modules)
    if(NOT DEFINED layer_of_${m})
      message(FATAL_ERROR "module ${m} has no layer in FLOWLENS_MODULE_LAYERS")
    endif()
    get_property(deps GLOBAL PROPERTY FLOWLENS_MODULE_DEPS_${m})
    list(REMOVE_ITEM deps "")
    foreach(d IN LISTS deps)
      string(REGEX REPLACE "^FlowLens::" "" d "${d}")
      if(d MATCHES "^Qt")
        message(FATAL_ERROR "module ${m} links ${d}: Qt belongs in app/ only")
      endif()
      if(m STREQUAL "core" AND NOT d MATCHES "^(Eigen3|Threads|nlohmann)")
        message(FATAL_ERROR "module core must not depend on ${d}")
      endif()
      if(m MATCHES "^(render|cutaway)$" AND DEFINED layer_of_${d} AND NOT d MATCHES "^(core|cutaway)$")
        message(FATAL_ERROR "module ${m} must depend on core only, not on ${d}")
      endif()
      if(m STREQUAL "cutaway" AND d STREQUAL "render")
        message(FATAL_ERROR "module cutaway must not depend on render: the optimiser stays free of OpenGL")
      endif()
      if(DEFINED layer_of_${d} AND NOT layer_of_${d} LESS layer_of_${m})
        message(FATAL_ERROR "module ${m} must not depend on ${d}: ${d} is not in a lower layer")
      endif()
    endforeach()
  endforeach()
  foreach(m IN LISTS modules)
    file(GLOB_RECURSE module_sources ${PROJECT_SOURCE_DIR}/modules/${m}/*.h ${PROJECT_SOURCE_DIR}/modules/${m}/*.cpp)
    foreach(f IN LISTS module_sources)
      file(STRINGS ${f} qt_includes REGEX "#include *[<\"]Q[A-Za-z]")
      if(qt_includes)
        message(FATAL_ERROR "${f} includes a Qt header: Qt belongs in app/ only")
      endif()
      file(STRINGS ${f} includes REGEX "#include \"flowlens/[a-z]+/")
      foreach(line IN LISTS includes)
        string(REGEX REPLACE ".*#include \"flowlens/([a-z]+)/.*" "\\1" d "${line}")
        if(NOT d STREQUAL m AND NOT layer_of_${d} LESS layer_of_${m})
          message(FATAL_ERROR "${f} includes flowlens/${d}: module ${m} may include lower layers only")
        endif()
      endforeach()
    endforeach()
  endforeach()
endfunction()

# flowlens_add_gtest(NAME SOURCES ... DEPS ... [LABEL unit|integration|peers|goal|slow])
# The one CTest label of every test of the executable (default unit); docs/TESTING.md says what
# each holds: `ctest -L unit` runs the fast in-process tests only.
function(flowlens_add_gtest name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  if(NOT ARG_LABEL MATCHES "^(unit|integration|peers|goal|slow)$")
    message(FATAL_ERROR "${name}: unknown test label '${ARG_LABEL}'")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${FLOWLENS_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${ARG_LABEL})
endfunction()
