# Warnings and sanitizers, applied through one interface target every project target links.
option(AUTOCOLOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AUTOCOLOR_NATIVE "Tune for the building machine's CPU (BMI2, AVX2 where present)" ON)

add_library(autocolor_options INTERFACE)
add_library(autocolor::options ALIAS autocolor_options)
target_compile_options(autocolor_options INTERFACE -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wpedantic)
if(AUTOCOLOR_NATIVE)
  # GCC 12.2 with AVX-512 (-march=native on a Zen 4 host) miscompiles 512-bit SLP-vectorised constant stores:
  # std::vector<double>{0.5, 0.5, 0, 0, 0, 0, 0, 0} comes out as eight 0.5. 256-bit vectors avoid it.
  target_compile_options(autocolor_options INTERFACE -march=native $<$<CXX_COMPILER_ID:GNU>:-mprefer-vector-width=256>)
endif()
if(AUTOCOLOR_SANITIZE)
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    message(FATAL_ERROR "AUTOCOLOR_SANITIZE wants a Debug or RelWithDebInfo build, not Release")
  endif()
  # -O1 as ASan's documentation advises: at -O0 the uninlined Eigen code runs ~200x slower than Release and the
  # scene-rendering tests outlast their time limits; -O1 keeps line-accurate reports.
  target_compile_options(autocolor_options INTERFACE -O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(autocolor_options INTERFACE -fsanitize=address,undefined)
endif()

# autocolor_quiet_gcc12_intrinsics(TARGET...): for targets whose code instantiates Eigen's AVX-512 kernels.
# GCC 12 reports -Wmaybe-uninitialized inside its own intrinsics headers, system headers though they are: their
# don't-care operands are self-initialised locals (`__m512d __Y = __Y;`, GCC bug 105593). The forced include
# reads those headers first under a pragma that ignores the warning in their text only; our code and Eigen's
# keep it.
function(autocolor_quiet_gcc12_intrinsics)
  if(AUTOCOLOR_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    foreach(target ${ARGN})
      target_compile_options(${target} PRIVATE "SHELL:-include ${PROJECT_SOURCE_DIR}/cmake/quiet_gcc12_intrinsics.hpp")
    endforeach()
  endif()
endfunction()
