// Tests of the image writer: PNG and EXR that OpenImageIO reads back with the right size and
// values, atomic replacement, and InputError for unknown formats and unwritable paths.
#include "render/image.hpp"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <unistd.h>

#include <filesystem>

#include "core/error.hpp"

namespace cb {
namespace {

namespace fs = std::filesystem;

// Half an 8-bit step, plus rounding slack for values exactly between two steps.
constexpr float kHalfStep = 0.5f / 255.0f + 1e-6f;

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("cb_image_test_" + std::to_string(getpid()));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

Image gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at(x, y) = {x / float(w), y / float(h), 1.5f};  // b > 1
  img.at(0, 0) = {-0.5f, 0.25f, 2.0f};
  return img;
}

std::vector<float> read_back(const fs::path& p, int& w, int& h, int& channels) {
  auto in = OIIO::ImageInput::open(p.string());
  EXPECT_TRUE(in) << p;
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  w = spec.width, h = spec.height, channels = spec.nchannels;
  std::vector<float> data(std::size_t(w) * std::size_t(h) * std::size_t(channels));
  EXPECT_TRUE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data()));
  in->close();
  return data;
}

TEST(WriteImage, ExrKeepsFloatValues) {
  TempDir dir;
  const Image img = gradient(7, 5);
  const fs::path p = dir.path / "out.exr";
  write_image(img, p);
  int w, h, c;
  const std::vector<float> data = read_back(p, w, h, c);
  ASSERT_EQ(w, 7);
  ASSERT_EQ(h, 5);
  ASSERT_EQ(c, 3);
  EXPECT_EQ(data[0], -0.5f);
  EXPECT_EQ(data[2], 2.0f);
  const std::size_t last = (std::size_t(4) * 7 + 6) * 3;
  EXPECT_EQ(data[last], 6 / 7.0f);
  EXPECT_EQ(data[last + 1], 4 / 5.0f);
}

TEST(WriteImage, PngClampsToEightBits) {
  TempDir dir;
  const Image img = gradient(9, 4);
  const fs::path p = dir.path / "out.png";
  write_image(img, p);
  int w, h, c;
  const std::vector<float> data = read_back(p, w, h, c);
  ASSERT_EQ(w, 9);
  ASSERT_EQ(h, 4);
  ASSERT_EQ(c, 3);
  EXPECT_EQ(data[0], 0.0f);   // -0.5 clamped
  EXPECT_EQ(data[2], 1.0f);   // 2.0 clamped
  EXPECT_NEAR(data[1], 0.25f, kHalfStep);
  const std::size_t px = (std::size_t(2) * 9 + 4) * 3;  // (4, 2)
  EXPECT_NEAR(data[px], 4 / 9.0f, kHalfStep);
  EXPECT_NEAR(data[px + 1], 2 / 4.0f, kHalfStep);
}

TEST(WriteImage, ReplacesAnExistingFileAndLeavesNoTemporary) {
  TempDir dir;
  const fs::path p = dir.path / "again.png";
  write_image(gradient(3, 3), p);
  write_image(gradient(5, 2), p);
  int w, h, c;
  read_back(p, w, h, c);
  EXPECT_EQ(w, 5);
  EXPECT_EQ(h, 2);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}), 1);
}

TEST(WriteImage, BadPathsAndFormatsAreInputErrors) {
  TempDir dir;
  const Image img = gradient(2, 2);
  EXPECT_THROW(write_image(img, dir.path / "out.nosuchformat"), InputError);
  EXPECT_THROW(write_image(img, dir.path / "noextension"), InputError);
  EXPECT_THROW(write_image(img, dir.path / "missing" / "dir" / "out.png"), InputError);
  EXPECT_THROW(write_image(Image{}, dir.path / "empty.png"), InputError);
  try {
    write_image(img, dir.path / "out.nosuchformat");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("out.nosuchformat"), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}), 0);
}

TEST(CheckImageOutput, RefusesWhatWriteImageWouldWithoutCreatingAFile) {
  TempDir dir;
  EXPECT_NO_THROW(check_image_output(dir.path / "out.png"));
  EXPECT_NO_THROW(check_image_output(dir.path / "out.exr"));
  EXPECT_THROW(check_image_output(dir.path / "out.nosuchformat"), InputError);
  EXPECT_THROW(check_image_output(dir.path / "noextension"), InputError);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator{}), 0);
}

}  // namespace
}  // namespace cb
