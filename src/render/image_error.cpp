// RMSE, relative MSE, PSNR and worst pixel of an image against a reference.
#include "render/image_error.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace cb {

ImageError image_error(const Image& image, const Image& reference) {
  if (image.width != reference.width || image.height != reference.height)
    throw UsageError("image error: sizes differ (" + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " vs reference " +
                     std::to_string(reference.width) + "x" + std::to_string(reference.height) +
                     ")");
  ImageError e;
  double se = 0.0, rel = 0.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      double pixel = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double a = image.at(x, y)[c], r = reference.at(x, y)[c];
        const double d2 = (a - r) * (a - r);
        se += d2;
        rel += d2 / (r * r + 0.01);
        pixel += std::fabs(a - r) / 3.0;
      }
      if (pixel > e.worst) e.worst = pixel, e.worst_x = x, e.worst_y = y;
    }
  const double n = 3.0 * double(image.width) * double(image.height);
  if (n > 0.0) {
    e.rmse = std::sqrt(se / n);
    e.rel_mse = rel / n;
  }
  e.psnr = e.rmse > 0.0 ? 20.0 * std::log10(1.0 / e.rmse) : std::numeric_limits<double>::infinity();
  return e;
}

nlohmann::json to_json(const ImageError& e) {
  return {{"rmse", e.rmse},
          {"rel_mse", e.rel_mse},
          {"psnr", std::isfinite(e.psnr) ? nlohmann::json(e.psnr) : nlohmann::json(nullptr)},
          {"worst", e.worst},
          {"worst_x", e.worst_x},
          {"worst_y", e.worst_y}};
}

}  // namespace cb
