#include "slvm/texture/texture_system.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <shared_mutex>

#include "oiio/loader.h"

namespace slvm::texture {

namespace {

enum class MapType { Texture, Shadow, Environment };

// What is known of one name: resolved once, shared read-only afterwards.
struct Entry {
    bool found = false;
    std::string path;
    const reyes_oiio::Map* map = nullptr;
    MapType type = MapType::Texture;
    reyes_oiio::MapInfo info;
};

std::vector<std::string> SplitPath(const std::string& path) {
    std::vector<std::string> dirs;
    size_t start = 0;
    while (start <= path.size()) {
        size_t end = path.find(':', start);
        if (end == std::string::npos) end = path.size();
        if (end > start) dirs.push_back(path.substr(start, end - start));
        start = end + 1;
    }
    return dirs;
}

// Centre and the two edge vectors of a quadrilateral of n-component corners
// in the built-ins' order (-u,-v), (+u,-v), (+u,+v), (-u,+v).
void QuadFrame(const float* corners, int n, float* centre, float* du, float* dv) {
    for (int c = 0; c < n; ++c) {
        float q0 = corners[c], q1 = corners[n + c], q2 = corners[2 * n + c], q3 = corners[3 * n + c];
        centre[c] = 0.25f * (q0 + q1 + q2 + q3);
        du[c] = 0.5f * ((q1 + q2) - (q0 + q3));
        dv[c] = 0.5f * ((q2 + q3) - (q0 + q1));
    }
}

// The OpenImageIO filtering chosen by the RI "filter" name.
reyes_oiio::LookupOptions MakeOptions(const vm::TextureParams& p) {
    reyes_oiio::LookupOptions o;
    o.firstChannel = p.firstChannel;
    o.sblur = p.sblur;
    o.tblur = p.tblur;
    o.swidth = p.swidth;
    o.twidth = p.twidth;
    o.fill = p.fill;
    if (p.filter == "box" || p.filter == "triangle") o.filter = reyes_oiio::LookupOptions::Filter::Trilinear;
    else if (p.filter == "point" || p.filter == "closest") o.filter = reyes_oiio::LookupOptions::Filter::Closest;
    // Anything else ("gaussian", the default): anisotropic, smart bicubic.
    return o;
}

void Fill(float* out, int n, float v) {
    for (int c = 0; c < n; ++c) out[c] = v;
}

// p * M (row vector) with homogeneous divide; false when w <= 0.
bool Project(const float m[16], const float p[3], float out[3]) {
    float r[4];
    for (int c = 0; c < 4; ++c) r[c] = p[0] * m[c] + p[1] * m[4 + c] + p[2] * m[8 + c] + m[12 + c];
    if (!(r[3] > 0)) return false;
    for (int c = 0; c < 3; ++c) out[c] = r[c] / r[3];
    return true;
}

// A deterministic value in [0,1) from the lookup's inputs and a sample index.
float Hash01(uint32_t seed, uint32_t i) {
    uint32_t h = seed ^ (i * 0x9e3779b9u);
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return float(h >> 8) * (1.0f / 16777216.0f);
}

uint32_t SeedOf(const float* v, int n) {
    uint32_t h = 2166136261u;
    for (int k = 0; k < n; ++k) {
        uint32_t bits;
        std::memcpy(&bits, &v[k], 4);
        h = (h ^ bits) * 16777619u;
    }
    return h;
}

} // namespace

struct TextureSystem::Impl {
    std::vector<std::string> dirs;
    ErrorHandler onError;
    std::once_flag cacheOnce;
    std::unique_ptr<reyes_oiio::TextureCache> cache;  // null until a map is opened; null if unloadable
    std::shared_mutex mutex;
    std::map<std::string, Entry, std::less<>> entries;

    std::string ResolvePath(std::string_view name) const {
        namespace fs = std::filesystem;
        std::error_code ec;
        std::string n(name);
        if (n.empty()) return {};
        if (fs::is_regular_file(n, ec)) return n;
        if (fs::path(n).is_absolute()) return {};
        for (const std::string& d : dirs) {
            std::string p = (fs::path(d) / n).string();
            if (fs::is_regular_file(p, ec)) return p;
        }
        return {};
    }

    // The OpenImageIO texture cache, made (and the module loaded) when the
    // first map file is opened; null when the module cannot be loaded,
    // which is reported once.
    reyes_oiio::TextureCache* Cache() {
        std::call_once(cacheOnce, [this] {
            std::string error;
            const reyes_oiio::Module* m = reyes_oiio::Load(&error);
            if (m) cache = m->createTextureCache();
            else if (onError) onError("texture maps: " + error);
            else std::fprintf(stderr, "error: texture maps: %s\n", error.c_str());
        });
        return cache.get();
    }

    const Entry& Find(std::string_view name) {
        {
            std::shared_lock lock(mutex);
            auto it = entries.find(name);
            if (it != entries.end()) return it->second;
        }
        Entry e = Load(name);
        std::unique_lock lock(mutex);
        return entries.emplace(std::string(name), std::move(e)).first->second;
    }

    Entry Load(std::string_view name) {
        Entry e;
        e.path = ResolvePath(name);
        if (e.path.empty()) return e;  // no file: OpenImageIO is not needed
        reyes_oiio::TextureCache* c = Cache();
        if (!c) return e;
        e.map = c->Open(e.path, &e.info);
        if (!e.map) return e;
        e.found = true;
        if (e.info.textureFormat == "Shadow") e.type = MapType::Shadow;
        else if (e.info.textureFormat.find("Environment") != std::string::npos) e.type = MapType::Environment;
        return e;
    }
};

TextureSystem::TextureSystem(const std::string& searchPath, ErrorHandler onError)
    : impl_(std::make_unique<Impl>()) {
    impl_->dirs = SplitPath(searchPath);
    impl_->onError = std::move(onError);
}

TextureSystem::~TextureSystem() = default;

std::string TextureSystem::Resolve(std::string_view name) {
    const Entry& e = impl_->Find(name);
    return e.found ? e.path : std::string();
}

namespace {

// One filtered lookup of n-component coordinates over a quadrilateral:
// lookup(cache, map, options, centre, du, dv) runs it; a missing map or a
// failed lookup gives the fill value and false.
template <int N, class F>
bool FilteredLookup(TextureSystem::Impl& impl, std::string_view name, const vm::TextureParams& params,
                    const float* corners, int nchannels, float* out, F lookup) {
    const Entry& e = impl.Find(name);
    bool ok = e.found;
    if (ok) {
        float c[N], du[N], dv[N];
        QuadFrame(corners, N, c, du, dv);
        ok = lookup(*impl.cache, e.map, MakeOptions(params), c, du, dv);
    }
    if (!ok) Fill(out, nchannels, params.fill);
    return ok;
}

} // namespace

bool TextureSystem::Texture(std::string_view name, const vm::TextureParams& params, const float st[8], int nchannels,
                            float* out) {
    return FilteredLookup<2>(*impl_, name, params, st, nchannels, out,
                             [&](reyes_oiio::TextureCache& cache, const reyes_oiio::Map* map,
                                 const reyes_oiio::LookupOptions& o, const float* c, const float* du,
                                 const float* dv) { return cache.Texture(map, o, c, du, dv, nchannels, out); });
}

bool TextureSystem::Environment(std::string_view name, const vm::TextureParams& params, const float dirs[12],
                                int nchannels, float* out) {
    return FilteredLookup<3>(*impl_, name, params, dirs, nchannels, out,
                             [&](reyes_oiio::TextureCache& cache, const reyes_oiio::Map* map,
                                 const reyes_oiio::LookupOptions& o, const float* c, const float* du,
                                 const float* dv) { return cache.Environment(map, o, c, du, dv, nchannels, out); });
}

bool TextureSystem::Shadow(std::string_view name, const vm::TextureParams& params, const float worldPoints[12],
                           int nchannels, float* out) {
    Fill(out, nchannels, 0.0f);
    const Entry& e = impl_->Find(name);
    if (!e.found || !e.info.hasMatrices || e.info.dataWidth <= 0 || e.info.dataHeight <= 0) return false;
    // Each corner in texel coordinates of the map and its depth in the map's camera.
    float corner[4][3];
    for (int k = 0; k < 4; ++k) {
        const float* p = &worldPoints[3 * k];
        float cam[3], screen[3];
        if (!Project(e.info.worldToCamera, p, cam) || !Project(e.info.worldToScreen, p, screen) || !(cam[2] > 0))
            return true;
        corner[k][0] = float(e.info.fullX) + 0.5f * (screen[0] + 1.0f) * float(e.info.fullWidth);
        corner[k][1] = float(e.info.fullY) + 0.5f * (1.0f - screen[1]) * float(e.info.fullHeight);
        corner[k][2] = cam[2];
    }
    // Filter widths scale the quadrilateral about its centre; blur widens it
    // by a fraction of the map's size.
    float c[3], du[3], dv[3];
    QuadFrame(&corner[0][0], 3, c, du, dv);
    const float sw = std::max(0.0f, params.swidth), tw = std::max(0.0f, params.twidth);
    const float blurX = std::max(0.0f, params.sblur) * float(e.info.fullWidth);
    const float blurY = std::max(0.0f, params.tblur) * float(e.info.fullHeight);
    const int n = params.samples >= 1.0f ? int(std::min(std::round(params.samples), 1024.0f)) : 1;  // NaN: 1
    const int side = std::max(1, int(std::ceil(std::sqrt(float(n)))));
    const uint32_t seed = SeedOf(&corner[0][0], 12);
    struct Sample {
        int x, y;
        float z;
    };
    std::vector<Sample> samples(static_cast<size_t>(n));
    int x0 = INT32_MAX, y0 = INT32_MAX, x1 = INT32_MIN, y1 = INT32_MIN;
    for (int i = 0; i < n; ++i) {
        // Stratified over a side x side grid, jittered, deterministic.
        float a = (float(i % side) + Hash01(seed, uint32_t(2 * i))) / float(side) - 0.5f;
        float b = (float((i / side) % side) + Hash01(seed, uint32_t(2 * i + 1))) / float(side) - 0.5f;
        float x = c[0] + a * sw * du[0] + b * tw * dv[0] + a * blurX;
        float y = c[1] + a * sw * du[1] + b * tw * dv[1] + b * blurY;
        float z = c[2] + a * du[2] + b * dv[2];
        // Far outside any map (a point projected near the light's eye
        // plane): clamped before the conversion, which would overflow.
        auto texel = [](float t) { return t > -1e9f && t < 1e9f ? int(std::floor(t)) : (t > 0.0f ? 1000000000 : -1000000000); };
        Sample s{texel(x), texel(y), z};
        samples[size_t(i)] = s;
        x0 = std::min(x0, s.x);
        y0 = std::min(y0, s.y);
        x1 = std::max(x1, s.x + 1);
        y1 = std::max(y1, s.y + 1);
    }
    // Only texels inside the stored pixels can shadow.
    x0 = std::max(x0, e.info.dataX);
    y0 = std::max(y0, e.info.dataY);
    x1 = std::min(x1, e.info.dataX + e.info.dataWidth);
    y1 = std::min(y1, e.info.dataY + e.info.dataHeight);
    if (x0 >= x1 || y0 >= y1) return true;
    const float bias = params.hasBias ? params.bias : 0.0f;
    const int ch = std::clamp(params.firstChannel, 0, std::max(0, e.info.channels - 1));
    const int64_t area = int64_t(x1 - x0) * int64_t(y1 - y0);
    thread_local std::vector<float> block;
    const bool useBlock = area <= 4096;
    if (useBlock) {
        block.resize(size_t(area));
        if (!impl_->cache->Texels(e.map, ch, x0, x1, y0, y1, block.data())) return false;
    }
    int shadowed = 0;
    for (const Sample& s : samples) {
        if (s.x < x0 || s.x >= x1 || s.y < y0 || s.y >= y1) continue;
        float depth;
        if (useBlock) depth = block[size_t(s.y - y0) * size_t(x1 - x0) + size_t(s.x - x0)];
        else if (!impl_->cache->Texels(e.map, ch, s.x, s.x + 1, s.y, s.y + 1, &depth)) return false;
        if (s.z - bias > depth) ++shadowed;
    }
    Fill(out, nchannels, float(shadowed) / float(n));
    return true;
}

bool TextureSystem::TextureInfo(std::string_view name, std::string_view dataname, vm::QueryValue& out) {
    const Entry& e = impl_->Find(name);
    if (dataname == "exists") {
        out.type = Type(BaseType::Float);
        out.floats = {e.found ? 1.0f : 0.0f};
        return true;
    }
    if (!e.found) return false;
    if (dataname == "resolution") {
        out.type = Type(BaseType::Float, 2);
        out.floats = {float(e.info.fullWidth), float(e.info.fullHeight)};
        return true;
    }
    if (dataname == "type") {
        out.type = Type(BaseType::String);
        out.strings = {e.type == MapType::Shadow ? "shadow" : e.type == MapType::Environment ? "environment" : "texture"};
        return true;
    }
    if (dataname == "channels") {
        out.type = Type(BaseType::Float);
        out.floats = {float(e.info.channels)};
        return true;
    }
    if ((dataname == "viewingmatrix" || dataname == "projectionmatrix") && e.info.hasMatrices) {
        const float* m = dataname == "viewingmatrix" ? e.info.worldToCamera : e.info.worldToScreen;
        out.type = Type(BaseType::Matrix);
        out.floats.assign(m, m + 16);
        return true;
    }
    return false;
}

// ---- TexturedServices ----

void PointsToWorld(const vm::Mat4& m, const float pts[12], float world[12]) {
    for (int k = 0; k < 4; ++k) {
        const float* p = &pts[3 * k];
        float r[4];
        for (int c = 0; c < 4; ++c) r[c] = p[0] * m(0, c) + p[1] * m(1, c) + p[2] * m(2, c) + m(3, c);
        float w = r[3] != 0 ? r[3] : 1.0f;
        for (int c = 0; c < 3; ++c) world[3 * k + c] = r[c] / w;
    }
}

bool TexturedServices::Texture(std::string_view name, const vm::TextureParams& params, const float st[8],
                               int nchannels, float* out) {
    return textures_.Texture(name, params, st, nchannels, out);
}

bool TexturedServices::Environment(std::string_view name, const vm::TextureParams& params, const float dirs[12],
                                   int nchannels, float* out) {
    return textures_.Environment(name, params, dirs, nchannels, out);
}

bool TexturedServices::Shadow(std::string_view name, const vm::TextureParams& params, const float pts[12],
                              int nchannels, float* out) {
    vm::Mat4 toWorld;
    if (!CurrentToSpace("world", Time(), toWorld)) toWorld = vm::Mat4::Identity();
    float world[12];
    PointsToWorld(toWorld, pts, world);
    return textures_.Shadow(name, params, world, nchannels, out);
}

bool TexturedServices::TextureInfo(std::string_view name, std::string_view dataname, vm::QueryValue& out) {
    return textures_.TextureInfo(name, dataname, out);
}

void TexturedServices::Warning(std::string_view text) {
    if (std::find(warnings.begin(), warnings.end(), text) != warnings.end()) return;
    warnings.emplace_back(text);
    if (printWarnings) RendererServices::Warning(text);
}

} // namespace slvm::texture
