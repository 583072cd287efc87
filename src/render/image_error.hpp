// Error of a rendered image against a reference: the figures of the accuracy experiments
// (RMSE, relative MSE, PSNR, and the worst pixel), over all pixels and channels.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "render/image.hpp"

namespace cb {

struct ImageError {
  double rmse = 0.0;     // sqrt(mean (a − r)²)
  double rel_mse = 0.0;  // mean (a − r)² / (r² + 0.01): weights dark regions as bright ones
  double psnr = 0.0;     // 20·log10(1 / rmse) dB, peak 1; infinite when identical
  double worst = 0.0;    // largest per-pixel mean |a − r| over the channels
  int worst_x = 0, worst_y = 0;
};

// Throws UsageError when the sizes differ.
ImageError image_error(const Image& image, const Image& reference);

nlohmann::json to_json(const ImageError& e);

}  // namespace cb
