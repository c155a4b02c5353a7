#pragma once
// One color's samples, view by view: each accepted frame's set as the one-surface test kept it, so that the pool
// can be tested again as one surface seen from several views (agreeing_views).

#include <cstddef>
#include <vector>

#include <opencv2/core/matx.hpp>

#include "core/learning/internal/sample_spread.hpp"

namespace autocolor::learning::internal {

struct AgreedSamples {
  std::vector<cv::Vec3b> samples;  // of the views that agree, in the order they were added
  std::size_t dropped_views = 0;
};

class ViewPool {
 public:
  void add(const std::vector<cv::Vec3b>& view) {
    if (view.empty()) return;
    views_.push_back(view);
    sample_count_ += view.size();
  }
  std::size_t sample_count() const { return sample_count_; }

  AgreedSamples agreeing(double outlier_sds, double shading_share, double face_chroma_share,
                         double view_chroma_reach) const {
    AgreedSamples agreed;
    const std::vector<std::size_t> kept =
        agreeing_views(views_, outlier_sds, shading_share, face_chroma_share, view_chroma_reach);
    for (std::size_t v : kept) agreed.samples.insert(agreed.samples.end(), views_[v].begin(), views_[v].end());
    agreed.dropped_views = views_.size() - kept.size();
    return agreed;
  }

 private:
  std::vector<std::vector<cv::Vec3b>> views_;
  std::size_t sample_count_ = 0;
};

}  // namespace autocolor::learning::internal
