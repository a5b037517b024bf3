// The `reyes` command: reads RIB, builds the graphics state, and renders
// each world block through the Reyes pipeline.

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <map>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "reyes/context.h"
#ifdef REYES_HAVE_PIPELINE
#include "reyes/pipeline/pipeline.h"
#endif
#include "reyes/scene.h"
#include "reyes/shader_params.h"
#include "rib/parser.h"
#include "rib/writer.h"
#include "slvm/compiler/find_shader.h"
#ifdef REYES_HAVE_PIPELINE
#include "slvm/vm/profile_report.h"
#endif

#ifndef REYES_VERSION
#define REYES_VERSION "0.0.0"
#endif

namespace {

/// What the command line asked for.
struct CommandLine {
  std::vector<std::string> files;
  int threads = 0;
  bool check = false;
  bool catrib = false;
  bool strict = false;
  bool stats = false;
  bool quiet = false;
  bool progress = false;
  std::string shaderPath;
  std::string profile;
  std::string profileReport;  // directory of the HTML report
  std::vector<float> crop;    // --crop: replaces CropWindow (xmin xmax ymin ymax)
  std::optional<int> frame;   // --frame: render only the world blocks of FrameBegin N
  std::vector<int> tile;      // --tile: COLUMNS ROWS COLUMN ROW of the scene's crop window
  bool listFrames = false;    // --list-frames: print each world block's frame number
  std::string displaySuffix;  // --display-suffix: NAME.EXT written as NAME.SUFFIX.EXT
  std::string manifest;       // --manifest: the display files written, after a clean run
  /// --profile or --profile-report: the interpreter counts its work.
  bool Profiling() const { return !profile.empty() || !profileReport.empty(); }
};

/// Set by SIGINT: the render stops after the buckets in flight. A signal
/// handler can reach nothing else, so this one flag is file-scope.
std::atomic<bool> interrupted{false};

extern "C" void OnInterrupt(int) {
  interrupted.store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
}

/// Prints what --stats reports for one world block.
void PrintSceneStats(const reyes::Scene& scene, int frame) {
  std::map<std::string, int> byKind;
  for (const reyes::Primitive& p : scene.primitives) ++byKind[std::string(rib::RequestName(p.Kind()))];
  std::fprintf(stderr, "reyes: world %d (%s:%d): %zu primitives, %zu lights\n", frame,
               scene.worldBegin.FileName().c_str(), scene.worldBegin.line, scene.primitives.size(),
               scene.lights.size());
  for (const auto& [kind, count] : byKind) std::fprintf(stderr, "  %-24s %d\n", kind.c_str(), count);
  if (scene.notRendered.empty()) return;
  std::fprintf(stderr, "  not rendered:\n");
  for (const reyes::NotRendered& n : scene.notRendered)
    std::fprintf(stderr, "    %-22s %d (first at %s:%d)\n", n.what.c_str(), n.count,
                 n.first.FileName().c_str(), n.first.line);
}

/// Hands requests on to `next` until the FrameEnd after the world block of
/// the frame asked for (when `active`; `worlds` counts that frame's world
/// blocks), and drops every request after it.
class FrameCut : public rib::Target {
 public:
  FrameCut(rib::Target& next, bool active, const int& worlds) : next_(next), active_(active), worlds_(worlds) {}
  void Handle(const rib::Request& r) override {
    if (done_) return;
    next_.Handle(r);
    if (active_ && worlds_ > 0 && r.id == rib::RequestId::FrameEnd) done_ = true;
  }

 private:
  rib::Target& next_;
  const bool active_;
  const int& worlds_;
  bool done_ = false;
};

/// Writes text to path through a temporary file, so a failed write leaves
/// no half file; on failure says so, naming the option that asked for it.
bool WriteTextFile(const std::string& text, const std::string& path, const char* option) {
  const std::string temp = path + ".tmp";
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  bool ok = f && std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (f && std::fclose(f) != 0) ok = false;
  if (ok && std::rename(temp.c_str(), path.c_str()) != 0) ok = false;
  if (!ok) {
    std::remove(temp.c_str());
    std::fprintf(stderr, "reyes: error: %s: cannot write %s\n", option, path.c_str());
  }
  return ok;
}

#ifdef REYES_HAVE_PIPELINE
/// Writes the shader profile as JSON to path.
bool WriteProfileJson(const slvm::vm::Profile& profile, const std::string& path, bool quiet) {
  if (!WriteTextFile(profile.ToJson() + "\n", path, "--profile")) return false;
  if (!quiet) std::fprintf(stderr, "reyes: shader profile written to %s\n", path.c_str());
  return true;
}

/// Writes what --profile and --profile-report ask for, then prints the
/// summary (each shader's most expensive lines) to stderr.
bool WriteProfile(const slvm::vm::Profile& profile, const CommandLine& cmd) {
  bool ok = true;
  if (!cmd.profile.empty()) ok = WriteProfileJson(profile, cmd.profile, cmd.quiet) && ok;
  if (!cmd.profileReport.empty()) {
    std::string error;
    if (slvm::vm::WriteProfileReport(profile, cmd.profileReport, &error)) {
      if (!cmd.quiet)
        std::fprintf(stderr, "reyes: shader profile report written to %s/index.html\n",
                     cmd.profileReport.c_str());
    } else {
      std::fprintf(stderr, "reyes: error: --profile-report: %s\n", error.c_str());
      ok = false;
    }
  }
  if (!cmd.quiet) {
    std::fprintf(stderr, "reyes: shader profile, the most expensive source lines of each shader:\n%s",
                 slvm::vm::ProfileSummary(profile).c_str());
  }
  return ok;
}
#endif

/// Writes the --manifest file: one line per display file written, "the
/// name the RIB gave<TAB>the file written", through a temporary file.
bool WriteManifest(const std::vector<std::pair<std::string, std::string>>& files, const std::string& path) {
  std::string text;
  for (const auto& [final, written] : files) {
    if (final.find_first_of("\t\n\r") != std::string::npos || written.find_first_of("\t\n\r") != std::string::npos) {
      std::fprintf(stderr, "reyes: error: --manifest: the display name \"%s\" holds a tab or a line break\n",
                   final.c_str());
      return false;
    }
    text += final + "\t" + written + "\n";
  }
  return WriteTextFile(text, path, "--manifest");
}

#ifdef REYES_HAVE_PIPELINE
/// --tile C R I J: column I of C and row J of R of the scene's own crop
/// window, split in whole pixels (column I spans pixels x0 + floor(I W / C)
/// up to x0 + floor((I + 1) W / C)), set as the render's crop window. The
/// NDC bound of pixel edge p is p / xres: the display's pixel rule,
/// ceil(xres * bound - 1/2), gives p back whatever the float rounding, so
/// the tiles partition the crop window's pixels exactly. False (an error
/// printed) when the tile holds no pixel.
bool TileWindow(const reyes::Scene& scene, const std::vector<int>& tile, reyes::RenderSettings* settings) {
  const reyes::Options& o = scene.options;
  const hider::PixelRect crop =
      hider::CropWindowPixels(o.xResolution, o.yResolution, float(o.cropWindow.xMin), float(o.cropWindow.xMax),
                              float(o.cropWindow.yMin), float(o.cropWindow.yMax));
  const long long w = crop.Width(), h = crop.Height();
  const int x0 = crop.x0 + int(w * tile[2] / tile[0]), x1 = crop.x0 + int(w * (tile[2] + 1) / tile[0]);
  const int y0 = crop.y0 + int(h * tile[3] / tile[1]), y1 = crop.y0 + int(h * (tile[3] + 1) / tile[1]);
  if (!(x0 < x1 && y0 < y1)) {
    std::fprintf(stderr,
                 "reyes: error: --tile %d %d %d %d: the crop window's %lldx%lld pixels leave this tile empty\n",
                 tile[0], tile[1], tile[2], tile[3], w, h);
    return false;
  }
  settings->overrideCrop = true;
  settings->cropWindow[0] = float(x0) / float(o.xResolution);
  settings->cropWindow[1] = float(x1) / float(o.xResolution);
  settings->cropWindow[2] = float(y0) / float(o.yResolution);
  settings->cropWindow[3] = float(y1) / float(o.yResolution);
  return true;
}
#endif

int Run(const CommandLine& cmd) {
  rib::StderrSink sink(cmd.quiet);
  rib::ParseOptions parseOptions;
  parseOptions.strict = cmd.strict;

  std::string shaderDefault = slvm::compiler::StandardShaderDir();
  if (!cmd.shaderPath.empty()) shaderDefault = cmd.shaderPath + ":" + shaderDefault;

  if (cmd.catrib) {
    // catrib prints the stream as parsed; archives are expanded so that the
    // output stands alone, and shader parameters are typed as a render would.
    rib::Writer writer(stdout);
    reyes::CatribTyping typing(writer, sink, shaderDefault);
    rib::Parser parser(typing, sink, parseOptions);
    for (const std::string& file : cmd.files) {
      parser.ParseFile(file);
      if (cmd.strict && sink.ErrorCount() > 0) break;
    }
    writer.Flush();
    return sink.ErrorCount() > 0 ? 1 : 0;
  }

  reyes::ContextOptions contextOptions;
  contextOptions.defaultSearchPaths["shader"] = shaderDefault;
  contextOptions.makeTextures = !cmd.check && !cmd.listFrames;

  int worlds = 0;
  int frameWorlds = 0;  // --frame: world blocks of the frame asked for
  std::vector<std::pair<std::string, std::string>> displayFiles;  // for --manifest
  int failedRenders = 0;
  int notRendered = 0;  // requests parsed but not rendered, over every world block
#ifdef REYES_HAVE_PIPELINE
  slvm::vm::Profile profile;  // --profile: every world block's shading, merged
#endif
  reyes::Context context(
      sink,
      [&](std::shared_ptr<const reyes::Scene> scene) {
        ++worlds;
        for (const reyes::NotRendered& n : scene->notRendered) notRendered += n.count;
        if (cmd.listFrames) {
          if (scene->options.inFrame) std::printf("%d\n", scene->options.frameNumber);
          else std::printf("-\n");
          return;
        }
        if (cmd.frame && !(scene->options.inFrame && scene->options.frameNumber == *cmd.frame)) return;
        ++frameWorlds;
        if (cmd.stats) PrintSceneStats(*scene, worlds);
#ifdef REYES_HAVE_PIPELINE
        if (cmd.check || interrupted.load()) return;
        reyes::RenderSettings settings;
        settings.cancel = &interrupted;
        settings.progress = cmd.progress && !cmd.quiet;
        settings.dicingRatio = cmd.stats;
        if (cmd.Profiling()) settings.profile = &profile;
        if (cmd.crop.size() == 4) {
          settings.overrideCrop = true;
          for (int k = 0; k < 4; ++k) settings.cropWindow[k] = cmd.crop[size_t(k)];
        }
        if (cmd.tile.size() == 4 && !TileWindow(*scene, cmd.tile, &settings)) {
          ++failedRenders;
          return;
        }
        settings.displaySuffix = cmd.displaySuffix;
        reyes::RenderStats stats;
        std::signal(SIGINT, OnInterrupt);
        bool ok = reyes::RenderScene(*scene, settings, sink, &stats);
        std::signal(SIGINT, SIG_DFL);
        if (!ok) ++failedRenders;
        displayFiles.insert(displayFiles.end(), stats.displayFiles.begin(), stats.displayFiles.end());
        if (cmd.stats) {
          std::fprintf(stderr, "reyes: world %d rendered:\n%s", worlds,
                       reyes::FormatRenderStats(stats).c_str());
        }
#endif
      },
      contextOptions);
  // --frame N: the requests after FrameEnd N are not this frame's (a
  // MakeShadow there serves the frame after it, reading what this frame's
  // tiles have not merged yet): once frame N's world block is rendered, its
  // FrameEnd is the last request handled.
  FrameCut cut(context, cmd.frame.has_value(), frameWorlds);
  rib::Parser parser(cut, sink, parseOptions);
  for (const std::string& file : cmd.files) {
    parser.ParseFile(file);
    if (cmd.strict && sink.ErrorCount() > 0) break;
  }
  context.Finish();

  if (cmd.listFrames) {
    std::fflush(stdout);
    return sink.ErrorCount() > 0 ? 1 : 0;
  }
  if (cmd.frame && frameWorlds == 0) {
    std::fprintf(stderr, "reyes: error: --frame %d: the stream has no world block inside FrameBegin %d\n", *cmd.frame,
                 *cmd.frame);
    return 1;
  }
  if (cmd.check) {
    if (!cmd.quiet)
      std::fprintf(
          stderr,
          "reyes: %d error(s), %d warning(s), %d world block(s), %d request(s) not rendered\n",
          sink.ErrorCount(), sink.WarningCount(), worlds, notRendered);
    return sink.ErrorCount() > 0 ? 1 : 0;
  }
#ifndef REYES_HAVE_PIPELINE
  if (worlds > 0) {
    std::fprintf(stderr,
                 "reyes: error: cannot render yet: the Reyes pipeline and the hider are not "
                 "implemented in this version; use --check or --catrib\n");
    return 1;
  }
#endif
#ifdef REYES_HAVE_PIPELINE
  if (cmd.Profiling() && !WriteProfile(profile, cmd)) return 1;
#endif
  if (interrupted.load()) return 130;
  if (sink.ErrorCount() > 0 || failedRenders > 0) return 1;
  if (!cmd.manifest.empty() && !WriteManifest(displayFiles, cmd.manifest)) return 1;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
#if defined(__GLIBC__)
  // Blocks of up to 1 MB come from the heap, and up to 4 MB of freed memory
  // stays there: the zlib state OpenEXR and libtiff allocate per compressed
  // chunk (about 256 KB), and the grids and plans of a render, were mapped
  // and unmapped again and again, each first touch a page fault (a third of
  // a 640x480 teapot render's time). Larger retention held more memory at
  // the peak (+1.2 MB on the 640x480 sphere) for no more speed.
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
  mallopt(M_TRIM_THRESHOLD, 4 << 20);
#endif
  CommandLine cmd;
  CLI::App app{"reyes: a RenderMan-compatible Reyes renderer. Reads RIB files (- for stdin)."};
  app.set_version_flag("--version", std::string("reyes ") + REYES_VERSION);
  app.add_option("files", cmd.files, "RIB files, read in turn as one stream (- reads stdin)")
      ->required();
  app.add_option("--threads", cmd.threads, "worker threads (default: all cores)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--check", cmd.check, "parse and validate only; exit 1 if any error");
  app.add_flag("--catrib", cmd.catrib, "write the parsed stream to stdout as canonical RIB");
  app.add_flag("--strict", cmd.strict, "the first error is fatal");
  app.add_flag("--stats", cmd.stats, "print end-of-frame statistics");
  app.add_option("--shaderpath", cmd.shaderPath, "colon-separated shader search path");
  app.add_flag("--quiet", cmd.quiet, "no warnings, no progress");
  app.add_flag("--progress", cmd.progress, "show bucket progress on stderr");
  app.add_option("--profile", cmd.profile, "write the shader profile (JSON) to this file");
  app.add_option("--crop", cmd.crop,
                 "XMIN XMAX YMIN YMAX: render this crop window instead of the scene's CropWindow (NDC, "
                 "0 <= min < max <= 1); its pixels are those of the whole render, bit for bit")
      ->expected(4)
      ->check([](const std::string& v) {
        try {
          size_t used = 0;
          const float f = std::stof(v, &used);
          if (used != v.size() || !(f >= 0.0f && f <= 1.0f)) return std::string("a crop bound lies in [0, 1]");
        } catch (const std::exception&) {
          return std::string("a crop bound is a number in [0, 1]");
        }
        return std::string();
      });
  app.add_option("--tile", cmd.tile,
                 "COLUMNS ROWS COLUMN ROW: render this tile of the scene's crop window split in whole pixels "
                 "(0-based COLUMN, ROW from the top left); merged, the tiles are the whole render bit for bit")
      ->expected(4)
      ->check(CLI::Range(0, 1 << 20));
  app.add_option("--frame", cmd.frame,
                 "render only the world blocks inside FrameBegin N (the others are read, not rendered)");
  app.add_flag("--list-frames", cmd.listFrames,
               "read only; print each world block's FrameBegin number (- outside any frame), one per line");
  app.add_option("--display-suffix", cmd.displaySuffix,
                 "write each display file NAME.EXT as NAME.SUFFIX.EXT (a farm tile beside the final name)")
      ->check([](const std::string& v) {
        if (v.empty() || v.find_first_of("/\t\n\r") != std::string::npos)
          return std::string("a suffix is a non-empty file name part, without '/', tab or line break");
        return std::string();
      });
  app.add_option("--manifest", cmd.manifest,
                 "after a render without error, write FILE: per display file written, the RIB's name, a tab, "
                 "the file written");
  app.add_option("--profile-report", cmd.profileReport,
                 "write the shader profile as an HTML report, DIR/index.html (implies profiling)");
  app.get_formatter()->column_width(24);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  if (cmd.check && cmd.catrib) {
    std::fprintf(stderr, "reyes: --check and --catrib exclude each other\n");
    return 2;
  }
  if (cmd.listFrames && (cmd.check || cmd.catrib)) {
    std::fprintf(stderr, "reyes: --list-frames excludes --check and --catrib\n");
    return 2;
  }
  if (cmd.tile.size() == 4 &&
      !(cmd.tile[0] >= 1 && cmd.tile[1] >= 1 && cmd.tile[2] < cmd.tile[0] && cmd.tile[3] < cmd.tile[1])) {
    std::fprintf(stderr, "reyes: --tile %d %d %d %d: COLUMNS and ROWS are at least 1, COLUMN < COLUMNS, ROW < ROWS\n",
                 cmd.tile[0], cmd.tile[1], cmd.tile[2], cmd.tile[3]);
    return 2;
  }
  if (cmd.tile.size() == 4 && cmd.crop.size() == 4) {
    std::fprintf(stderr, "reyes: --tile and --crop exclude each other\n");
    return 2;
  }
  if (cmd.crop.size() == 4 && !(cmd.crop[0] < cmd.crop[1] && cmd.crop[2] < cmd.crop[3])) {
    std::fprintf(stderr, "reyes: --crop %g %g %g %g: the window is empty (XMIN < XMAX and YMIN < YMAX)\n",
                 double(cmd.crop[0]), double(cmd.crop[1]), double(cmd.crop[2]), double(cmd.crop[3]));
    return 2;
  }
  int threads = cmd.threads > 0 ? cmd.threads : tbb::info::default_concurrency();
  tbb::global_control threadLimit(tbb::global_control::max_allowed_parallelism, threads);
  return Run(cmd);
}
