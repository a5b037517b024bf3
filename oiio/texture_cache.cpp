// Map reads through one OpenImageIO TextureSystem per cache.

#include <OpenImageIO/Imath.h>
#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <deque>
#include <mutex>

#include "oiio/parts.h"

namespace reyes_oiio {

struct Map {
  OIIO::ustring path;
  OIIO::TextureSystem::TextureHandle* handle = nullptr;
};

namespace {

OIIO::TextureOpt MakeOpt(const LookupOptions& o) {
  OIIO::TextureOpt opt;
  opt.firstchannel = std::max(0, o.firstChannel);
  opt.sblur = std::max(0.0f, o.sblur);
  opt.tblur = std::max(0.0f, o.tblur);
  opt.swidth = std::max(0.0f, o.swidth);
  opt.twidth = std::max(0.0f, o.twidth);
  opt.fill = o.fill;
  switch (o.filter) {
    case LookupOptions::Filter::Trilinear:
      opt.mipmode = OIIO::TextureOpt::MipModeTrilinear;
      opt.interpmode = OIIO::TextureOpt::InterpBilinear;
      break;
    case LookupOptions::Filter::Closest:
      opt.mipmode = OIIO::TextureOpt::MipModeOneLevel;
      opt.interpmode = OIIO::TextureOpt::InterpClosest;
      break;
    case LookupOptions::Filter::Anisotropic: break;  // OpenImageIO's default
  }
  return opt;
}

class OiioTextureCache final : public TextureCache {
 public:
  OiioTextureCache() {
    // A private ImageCache (shared = false).
    ts_ = OIIO::TextureSystem::create(false);
    // Maps that were not made by MakeTexture still work, untiled and unmipped.
    ts_->attribute("automip", 1);
    ts_->attribute("autotile", 64);
    // Lat-long maps follow RenderMan: +z is up (OpenImageIO defaults to +y).
    ts_->attribute("latlong_up", "z");
  }
  // teardown_imagecache = true: the private ImageCache goes with the system.
  ~OiioTextureCache() override { OIIO::TextureSystem::destroy(ts_, true); }

  const Map* Open(const std::string& file, MapInfo* info) override {
    OIIO::ustring path(file);
    OIIO::ImageSpec spec;
    if (!ts_->get_imagespec(path, 0, spec)) {
      (void)ts_->geterror();
      return nullptr;
    }
    OIIO::TextureSystem::TextureHandle* handle = ts_->get_texture_handle(path);
    if (!handle) {
      (void)ts_->geterror();
      return nullptr;
    }
    info->channels = spec.nchannels;
    info->dataX = spec.x;
    info->dataY = spec.y;
    info->dataWidth = spec.width;
    info->dataHeight = spec.height;
    info->fullX = spec.full_x;
    info->fullY = spec.full_y;
    info->fullWidth = spec.full_width > 0 ? spec.full_width : spec.width;
    info->fullHeight = spec.full_height > 0 ? spec.full_height : spec.height;
    info->textureFormat = spec.get_string_attribute("textureformat");
    info->hasMatrices = spec.getattribute("worldtocamera", OIIO::TypeMatrix, info->worldToCamera) &&
                        spec.getattribute("worldtoscreen", OIIO::TypeMatrix, info->worldToScreen);
    std::lock_guard<std::mutex> lock(mutex_);
    return &maps_.emplace_back(Map{path, handle});
  }

  bool Texture(const Map* map, const LookupOptions& options, const float c[2], const float du[2],
               const float dv[2], int nchannels, float* out) override {
    OIIO::TextureOpt opt = MakeOpt(options);
    bool ok = ts_->texture(map->handle, ts_->get_perthread_info(), opt, c[0], c[1], du[0], du[1], dv[0], dv[1],
                           nchannels, out);
    if (!ok) (void)ts_->geterror();
    return ok;
  }

  bool Environment(const Map* map, const LookupOptions& options, const float c[3], const float du[3],
                   const float dv[3], int nchannels, float* out) override {
    OIIO::TextureOpt opt = MakeOpt(options);
    bool ok = ts_->environment(map->handle, ts_->get_perthread_info(), opt, Imath::V3f(c[0], c[1], c[2]),
                               Imath::V3f(du[0], du[1], du[2]), Imath::V3f(dv[0], dv[1], dv[2]), nchannels, out);
    if (!ok) (void)ts_->geterror();
    return ok;
  }

  bool Texels(const Map* map, int ch, int x0, int x1, int y0, int y1, float* out) override {
    bool ok = ts_->imagecache()->get_pixels(map->path, 0, 0, x0, x1, y0, y1, 0, 1, ch, ch + 1, OIIO::TypeFloat,
                                            out);
    if (!ok) (void)ts_->imagecache()->geterror();
    return ok;
  }

 private:
  OIIO::TextureSystem* ts_ = nullptr;
  std::mutex mutex_;
  std::deque<Map> maps_;  // stable addresses
};

}  // namespace

std::unique_ptr<TextureCache> CreateTextureCache() { return std::make_unique<OiioTextureCache>(); }

}  // namespace reyes_oiio
