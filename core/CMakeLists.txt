# The paper's algorithms, one small library per concern (DESIGN §4). Pure: no I/O, no clock, no global RNG.
foreach(module color illumination world vision localization learning planning agent)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
