#include "render/image.hpp"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <system_error>

#include "core/error.hpp"

namespace cb {

namespace {

bool float_format(std::string ext) {
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".exr" || ext == ".hdr" || ext == ".pfm" || ext == ".tif" || ext == ".tiff";
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& why) {
  throw InputError(path.string() + ": cannot write image: " + why);
}

}  // namespace

void write_image(const Image& image, const std::filesystem::path& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != std::size_t(image.width) * std::size_t(image.height))
    fail(path, "image has no pixels or a wrong pixel count");
  const std::string ext = path.extension().string();
  if (ext.empty()) fail(path, "no file extension to choose a format by");
  // The temporary keeps the extension: OpenImageIO picks the format from the name.
  std::filesystem::path tmp = path;
  std::string tmp_name(1, '.');  // hidden; appended piecewise (GCC 12 -Wrestrict false alarm)
  tmp_name += path.stem().string();
  tmp_name += ".tmp" + std::to_string(getpid());
  tmp_name += ext;
  tmp.replace_filename(tmp_name);

  auto out = OIIO::ImageOutput::create(tmp.string());
  if (!out) fail(path, "unknown image format '" + ext + "'");
  const bool keep_float = float_format(ext);
  OIIO::ImageSpec spec(image.width, image.height, 3,
                       keep_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  std::vector<float> data(image.pixels.size() * 3);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = image.pixels[i][c];
      data[i * 3 + std::size_t(c)] = keep_float ? v : std::clamp(v, 0.0f, 1.0f);
    }
  if (!out->open(tmp.string(), spec)) fail(path, out->geterror());
  const bool ok = out->write_image(OIIO::TypeDesc::FLOAT, data.data());
  const std::string write_error = ok ? "" : out->geterror();
  const bool closed = out->close();
  std::error_code ec;
  if (!ok || !closed) {
    std::filesystem::remove(tmp, ec);
    fail(path, ok ? out->geterror() : write_error);
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    fail(path, "cannot rename into place: " + why);
  }
}

Image read_image(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) throw InputError(path.string() + ": cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec spec = in->spec();
  const int channels = spec.nchannels;
  if (spec.width <= 0 || spec.height <= 0 || channels < 1)
    throw InputError(path.string() + ": image has no pixels");
  std::vector<float> data(std::size_t(spec.width) * std::size_t(spec.height) *
                          std::size_t(channels));
  if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, data.data()))
    throw InputError(path.string() + ": cannot read image: " + in->geterror());
  Image img(spec.width, spec.height);
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float v = data[i * std::size_t(channels) + std::size_t(std::min(c, channels - 1))];
      if (!std::isfinite(v))
        throw InputError(path.string() + ": image has a NaN or infinite pixel");
      img.pixels[i][c] = v;
    }
  return img;
}

}  // namespace cb
