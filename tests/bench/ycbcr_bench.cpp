#include <benchmark/benchmark.h>

#include "core/color/ycbcr.hpp"

namespace {

// Frame conversion for previews; not on the per-frame hot path, measured so a regression shows.
void BM_YccImageToBgr(benchmark::State& state) {
  autocolor::color::YccImage frame(160, 208, cv::Vec3b(120, 110, 140));
  for (auto _ : state) benchmark::DoNotOptimize(autocolor::color::ycc_image_to_bgr(frame));
  state.SetItemsProcessed(state.iterations() * frame.total());
}
BENCHMARK(BM_YccImageToBgr);

}  // namespace
