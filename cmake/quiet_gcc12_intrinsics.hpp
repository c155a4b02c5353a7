// Force-included first by autocolor_quiet_gcc12_intrinsics() (cmake/AutocolorOptions.cmake): GCC's intrinsics
// headers under a pragma, so that GCC 12's false -Wmaybe-uninitialized inside them is ignored in their text only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
