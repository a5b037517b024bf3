// The OpenImageIO module's one exported symbol.

#include "oiio/parts.h"

extern "C" __attribute__((visibility("default"))) const reyes_oiio::Module* reyes_oiio_module() {
  static const reyes_oiio::Module table = [] {
    reyes_oiio::Module m;
    m.createTextureCache = reyes_oiio::CreateTextureCache;
    m.makeFromImage = reyes_oiio::MakeFromImage;
    m.makeCubeFace = reyes_oiio::MakeCubeFace;
    m.makeShadow = reyes_oiio::MakeShadow;
    m.filterName = reyes_oiio::FilterName;
    return m;
  }();
  return &table;
}
