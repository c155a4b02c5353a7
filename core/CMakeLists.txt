# The paper's algorithms, one small library per concern (DESIGN §4). Pure: no I/O, no clock, no global RNG.
foreach(module color illumination world vision localization agent learning planning)
  add_subdirectory(${module})
endforeach()
