# Helpers so that every library, executable and test is declared the same way.

# autocolor_library(NAME SOURCES ... [PUBLIC deps...] [PRIVATE deps...])
# Creates autocolor_NAME with the alias autocolor::NAME; headers are included from the repository root.
function(autocolor_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(autocolor_${name} STATIC ${ARG_SOURCES})
  add_library(autocolor::${name} ALIAS autocolor_${name})
  target_include_directories(autocolor_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(autocolor_${name} PUBLIC ${ARG_PUBLIC} PRIVATE autocolor::options ${ARG_PRIVATE})
endfunction()

# autocolor_test(NAME SOURCES ... [DEPS ...] [TIMEOUT seconds]): one GoogleTest executable, its tests registered
# with ctest, each allowed 300 s unless TIMEOUT says otherwise.
function(autocolor_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  target_link_libraries(${name} PRIVATE autocolor::options autocolor::test_support ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  # Under LeakSanitizer OpenCV's gphoto2 capture backend is switched off: probing for USB cameras leaks inside
  # libgphoto2 (not ours) whenever a VideoCapture opens a file.
  set(sanitizer_environment $<$<BOOL:${AUTOCOLOR_SANITIZE}>:OPENCV_VIDEOIO_PRIORITY_GPHOTO2=0>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${ARG_TIMEOUT} ENVIRONMENT "${sanitizer_environment}")
endfunction()
