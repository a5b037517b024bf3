#include "reyes/make_texture.h"

#include <string>

#include "slvm/texture/make_texture.h"

namespace reyes {

namespace {

// Positional argument i as a string ("" when missing or not a string).
std::string StringArg(const rib::Request& r, size_t i) {
  return i < r.args.size() && !r.args[i].strings.empty() ? r.args[i].strings[0] : std::string();
}

float FloatArg(const rib::Request& r, size_t i, float fallback) {
  return i < r.args.size() && !r.args[i].floats.empty() ? r.args[i].floats[0] : fallback;
}

// The filter and widths starting at argument `first`.
slvm::texture::MakeSettings Filter(const rib::Request& r, size_t first) {
  slvm::texture::MakeSettings s;
  std::string filter = StringArg(r, first);
  if (!filter.empty()) s.filter = filter;
  s.swidth = FloatArg(r, first + 1, s.swidth);
  s.twidth = FloatArg(r, first + 2, s.twidth);
  return s;
}

}  // namespace

void MakeTextureRequest(const rib::Request& r, rib::DiagnosticSink& sink) {
  std::string error;
  bool ok = true;
  std::string request;
  switch (r.id) {
    case rib::RequestId::MakeTexture: {
      request = "MakeTexture";
      slvm::texture::MakeSettings s = Filter(r, 4);
      s.swrap = StringArg(r, 2);
      s.twrap = StringArg(r, 3);
      ok = slvm::texture::MakeTextureFile(StringArg(r, 0), StringArg(r, 1), s, &error);
      break;
    }
    case rib::RequestId::MakeLatLongEnvironment:
      request = "MakeLatLongEnvironment";
      ok = slvm::texture::MakeLatLongFile(StringArg(r, 0), StringArg(r, 1), Filter(r, 2), &error);
      break;
    case rib::RequestId::MakeCubeFaceEnvironment: {
      request = "MakeCubeFaceEnvironment";
      std::string faces[6];
      for (size_t f = 0; f < 6; ++f) faces[f] = StringArg(r, f);
      ok = slvm::texture::MakeCubeFaceFile(faces, StringArg(r, 6), FloatArg(r, 7, 90.0f), Filter(r, 8),
                                           &error);
      break;
    }
    case rib::RequestId::MakeShadow:
      request = "MakeShadow";
      ok = slvm::texture::MakeShadowFile(StringArg(r, 0), StringArg(r, 1), &error);
      break;
    default: return;
  }
  if (!ok) sink.Error(r.loc, request + ": " + error);
}

}  // namespace reyes
