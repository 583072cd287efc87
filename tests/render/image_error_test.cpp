// Tests of the image error figures against hand-computed values.
#include "render/image_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"

namespace cb {
namespace {

TEST(ImageError, KnownValues) {
  Image ref(2, 1, Vec3(0.5f)), img(2, 1, Vec3(0.5f));
  img.at(1, 0) = Vec3(0.6f, 0.5f, 0.5f);
  const ImageError e = image_error(img, ref);
  EXPECT_NEAR(e.rmse, std::sqrt(0.01 / 6.0), 1e-7);
  EXPECT_NEAR(e.rel_mse, 0.01 / 0.26 / 6.0, 1e-7);
  EXPECT_NEAR(e.psnr, 20.0 * std::log10(1.0 / e.rmse), 1e-9);
  EXPECT_NEAR(e.worst, 0.1 / 3.0, 1e-7);
  EXPECT_EQ(e.worst_x, 1);
  EXPECT_EQ(e.worst_y, 0);
  EXPECT_TRUE(std::isinf(image_error(ref, ref).psnr));
  EXPECT_THROW(image_error(Image(1, 1), ref), UsageError);
}

}  // namespace
}  // namespace cb
