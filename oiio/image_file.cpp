// Writing whole images (the TIFF, PNG and depth-map displays) with OpenImageIO.

#include <OpenImageIO/imageio.h>

#include "oiio/parts.h"

namespace reyes_oiio {

bool WriteImage(const ImageFile& image, std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  const OIIO::TypeDesc type = image.pixel == ImageFile::Pixel::UInt8    ? OIIO::TypeDesc::UINT8
                              : image.pixel == ImageFile::Pixel::UInt16 ? OIIO::TypeDesc::UINT16
                                                                        : OIIO::TypeDesc::FLOAT;
  OIIO::ImageSpec spec(image.width, image.height, int(image.channels.size()), type);
  spec.x = image.x;
  spec.y = image.y;
  spec.full_x = 0;
  spec.full_y = 0;
  spec.full_width = image.fullWidth;
  spec.full_height = image.fullHeight;
  spec.channelnames = image.channels;
  spec.alpha_channel = image.alphaChannel;
  spec.z_channel = image.zChannel;
  if (image.hasMatrices) {
    spec.attribute("worldtocamera", OIIO::TypeMatrix, image.worldToCamera);
    spec.attribute("worldtoscreen", OIIO::TypeMatrix, image.worldToScreen);
  }
  auto out = OIIO::ImageOutput::create(image.format);
  if (!out) {
    (void)OIIO::geterror();
    return fail("no " + image.format + " writer");
  }
  if (!out->open(image.path, spec)) return fail(out->geterror());
  bool ok = out->write_image(type, image.pixels);
  ok = out->close() && ok;
  if (!ok) return fail(out->geterror());
  return true;
}

}  // namespace reyes_oiio
