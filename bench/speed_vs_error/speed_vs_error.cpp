// speed_vs_error: renders benchmark scenes over a grid of ShadingRate x
// PixelSamples with the `reyes` command, measures wall time, CPU time and
// peak memory of each render (wait4 rusage) and its micropolygons (--stats),
// compares each image with a converged reference (imgdiff), marks the Pareto
// front of time against RMS error, and writes a markdown table and an SVG
// plot per scene. Not a test: figures depend on the machine and its load.

#include <CLI/CLI.hpp>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/speed_vs_error/generated_scenes.h"
#include "tools/imgdiff/imgdiff.h"

namespace fs = std::filesystem;

namespace {

/// A benchmark scene: a committed RIB file or a generator.
struct BenchScene {
  std::string name;
  std::string file;                            // relative to the source tree, or empty
  std::function<bool(std::FILE*)> generate;    // when file is empty
};

std::vector<BenchScene> Scenes() {
  return {
      {"spheres1", "", [](std::FILE* f) { return speedbench::WriteSpheresRib(1, f); }},
      {"spheres100", "", [](std::FILE* f) { return speedbench::WriteSpheresRib(100, f); }},
      {"spheres10000", "", [](std::FILE* f) { return speedbench::WriteSpheresRib(10000, f); }},
      {"landscape", "scenes/bench/landscape.rib", nullptr},
      {"teapot", "scenes/bench/teapot.rib", nullptr},
      {"trimesh1m", "", [](std::FILE* f) { return speedbench::WriteTriangleMeshRib(1000000, f); }},
      {"transparency", "scenes/bench/transparency.rib", nullptr},
      {"figurine", "scenes/bench/figurine.rib", nullptr},
      {"nurbs", "", [](std::FILE* f) { return speedbench::WriteNurbsRib(f); }},
      {"hair100k", "", [](std::FILE* f) { return speedbench::WriteHairRib(100000, f); }},
      {"points1m", "", [](std::FILE* f) { return speedbench::WritePointsRib(1000000, f); }},
      {"motion", "scenes/bench/motion.rib", nullptr},
      {"dof", "scenes/bench/dof.rib", nullptr},
  };
}

/// One render and what it cost.
struct Run {
  double shadingRate = 1;
  int pixelSamples = 1;
  bool ok = false;
  double wall = 0, cpu = 0, peakMb = 0;
  unsigned long long micropolygons = 0;
  double rms = 0, max = 0;
  bool pareto = false;
};

struct Config {
  std::string source = REYES_SOURCE_DIR;
  std::string reyes = REYES_EXE;
  fs::path out;
  int width = 320, height = 240;
  int threads = 1;
  double refRate = 0.0625;
  int refSamples = 16;
  bool rerenderRef = false;
  bool useWall = false;
};

// Copies the scene without its Format, PixelSamples, ShadingRate and Display
// lines (each on its own line in the benchmark scenes), so that a header
// file read first decides them.
bool WriteBody(const BenchScene& scene, const Config& cfg, const fs::path& body, std::string* error) {
  const fs::path raw = body.string() + ".raw";
  if (scene.file.empty()) {
    std::FILE* f = std::fopen(raw.c_str(), "w");
    if (!f || !scene.generate(f) || std::fclose(f) != 0) {
      *error = "cannot write " + raw.string();
      return false;
    }
  }
  const fs::path input = scene.file.empty() ? raw : fs::path(cfg.source) / scene.file;
  std::ifstream in(input);
  std::ofstream out(body);
  if (!in || !out) {
    *error = "cannot read " + input.string() + " or write " + body.string();
    return false;
  }
  std::string line;
  while (std::getline(in, line)) {
    std::size_t i = line.find_first_not_of(" \t");
    std::string_view first = i == std::string::npos ? std::string_view() : std::string_view(line).substr(i);
    auto starts = [&](std::string_view word) {
      return first.substr(0, word.size()) == word && (first.size() == word.size() || first[word.size()] == ' ');
    };
    if (starts("Format") || starts("PixelSamples") || starts("ShadingRate") || starts("Display")) continue;
    out << line << '\n';
  }
  if (scene.file.empty()) fs::remove(raw);
  return bool(out);
}

// Runs a command with its output in `log`; fills the wall and CPU time and
// peak memory of *run. False (with *error) if it could not run or failed.
bool Execute(std::vector<std::string> args, const fs::path& log, Run* run, std::string* error) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    *error = std::string("fork: ") + std::strerror(errno);
    return false;
  }
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) < 0) {
    *error = std::string("wait4: ") + std::strerror(errno);
    return false;
  }
  run->wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run->cpu = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
             1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  run->peakMb = double(usage.ru_maxrss) / 1024.0;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    *error = args[0] + " failed (status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
             "), see " + log.string();
    return false;
  }
  return true;
}

// Renders body with the settings; fills the cost fields of *run.
bool Render(const Config& cfg, const fs::path& body, const fs::path& image, Run* run, std::string* error) {
  const fs::path header = image.string() + ".header.rib";
  const fs::path log = image.string() + ".log";
  {
    std::ofstream h(header);
    h << "Display \"" << image.string() << "\" \"openexr\" \"rgba\" \"string type\" \"float\"\n"
      << "Format " << cfg.width << " " << cfg.height << " 1\n"
      << "PixelSamples " << run->pixelSamples << " " << run->pixelSamples << "\n"
      << "ShadingRate " << run->shadingRate << "\n";
  }
  const std::string shaderPath = cfg.source + "/scenes/bench/shaders:" + cfg.source + "/shaders";
  const std::string threads = std::to_string(cfg.threads);
  std::vector<std::string> args = {cfg.reyes, "--stats", "--quiet", "--threads", threads,
                                   "--shaderpath", shaderPath, header.string(), body.string()};
  if (!Execute(args, log, run, error)) return false;
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    // "  micropolygons   N (...)": the diced count, not the other lines naming micropolygons.
    const std::string key = "  micropolygons ";
    if (line.compare(0, key.size(), key) == 0) run->micropolygons = std::strtoull(line.c_str() + key.size(), nullptr, 10);
  }
  fs::remove(header);
  return true;
}

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string RunName(double rate, int samples) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "sr%g_ps%d", rate, samples);
  return buf;
}

void MarkPareto(std::vector<Run>& runs, bool useWall) {
  for (Run& r : runs) {
    if (!r.ok) continue;
    r.pareto = true;
    const double t = useWall ? r.wall : r.cpu;
    for (const Run& o : runs) {
      if (!o.ok || &o == &r) continue;
      const double ot = useWall ? o.wall : o.cpu;
      if (ot <= t && o.rms <= r.rms && (ot < t || o.rms < r.rms)) {
        r.pareto = false;
        break;
      }
    }
  }
}

// Error against time on log axes, the Pareto front joined and in red.
std::string Svg(const std::string& title, const std::vector<Run>& runs, bool useWall) {
  const double W = 720, H = 480, left = 70, right = 20, top = 40, bottom = 50;
  double tmin = 1e300, tmax = 0, emin = 1e300, emax = 0;
  for (const Run& r : runs) {
    if (!r.ok) continue;
    const double t = std::max(useWall ? r.wall : r.cpu, 1e-3), e = std::max(r.rms, 1e-6);
    tmin = std::min(tmin, t);
    tmax = std::max(tmax, t);
    emin = std::min(emin, e);
    emax = std::max(emax, e);
  }
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << title << "</text>\n";
  if (tmax <= 0) {
    s << "<text x=\"" << W / 2 << "\" y=\"" << H / 2 << "\" text-anchor=\"middle\">no successful render</text>\n</svg>\n";
    return s.str();
  }
  const double x0 = std::floor(std::log10(tmin)), x1 = std::max(x0 + 1, std::ceil(std::log10(tmax)));
  const double y0 = std::floor(std::log10(emin)), y1 = std::max(y0 + 1, std::ceil(std::log10(emax)));
  auto px = [&](double t) { return left + (std::log10(std::max(t, 1e-3)) - x0) / (x1 - x0) * (W - left - right); };
  auto py = [&](double e) {
    return H - bottom - (std::log10(std::max(e, 1e-6)) - y0) / (y1 - y0) * (H - top - bottom);
  };
  s << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << W - left - right << "\" height=\""
    << H - top - bottom << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double d = x0; d <= x1 + 1e-9; d += 1) {
    for (int m = 1; m < 10 && d + std::log10(m) <= x1 + 1e-9; ++m) {
      const double x = px(std::pow(10.0, d) * m);
      s << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << H - bottom
        << "\" stroke=\"" << (m == 1 ? "#bbb" : "#eee") << "\"/>\n";
    }
    s << "<text x=\"" << px(std::pow(10.0, d)) << "\" y=\"" << H - bottom + 16 << "\" text-anchor=\"middle\">"
      << Fmt("%g", std::pow(10.0, d)) << "</text>\n";
  }
  for (double d = y0; d <= y1 + 1e-9; d += 1) {
    for (int m = 1; m < 10 && d + std::log10(m) <= y1 + 1e-9; ++m) {
      const double y = py(std::pow(10.0, d) * m);
      s << "<line x1=\"" << left << "\" y1=\"" << y << "\" x2=\"" << W - right << "\" y2=\"" << y
        << "\" stroke=\"" << (m == 1 ? "#bbb" : "#eee") << "\"/>\n";
    }
    s << "<text x=\"" << left - 6 << "\" y=\"" << py(std::pow(10.0, d)) + 4 << "\" text-anchor=\"end\">"
      << Fmt("%g", std::pow(10.0, d)) << "</text>\n";
  }
  s << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">"
    << (useWall ? "wall" : "CPU") << " time (s, log)</text>\n";
  s << "<text transform=\"translate(18," << (top + H - bottom) / 2
    << ") rotate(-90)\" text-anchor=\"middle\">RMS error against the reference (log)</text>\n";
  std::vector<const Run*> front;
  for (const Run& r : runs)
    if (r.ok && r.pareto) front.push_back(&r);
  std::sort(front.begin(), front.end(),
            [&](const Run* a, const Run* b) { return (useWall ? a->wall : a->cpu) < (useWall ? b->wall : b->cpu); });
  if (front.size() > 1) {
    s << "<polyline fill=\"none\" stroke=\"#d22\" stroke-width=\"1.5\" points=\"";
    for (const Run* r : front) s << px(useWall ? r->wall : r->cpu) << "," << py(r->rms) << " ";
    s << "\"/>\n";
  }
  for (const Run& r : runs) {
    if (!r.ok) continue;
    const double x = px(useWall ? r.wall : r.cpu), y = py(r.rms);
    s << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"4\" "
      << (r.pareto ? "fill=\"#d22\" stroke=\"#900\"" : "fill=\"none\" stroke=\"#555\"") << "/>\n";
    s << "<text x=\"" << x + 6 << "\" y=\"" << y - 5 << "\" font-size=\"9\" fill=\"#333\">" << Fmt("%g", r.shadingRate)
      << "/" << r.pixelSamples << "</text>\n";
  }
  s << "<text x=\"" << W - right - 4 << "\" y=\"" << top + 14
    << "\" text-anchor=\"end\" font-size=\"10\">labels: ShadingRate/PixelSamples; red: Pareto front</text>\n";
  s << "</svg>\n";
  return s.str();
}

std::vector<double> ParseList(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double d = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !(d > 0)) throw CLI::ValidationError("bad list item '" + item + "'");
    v.push_back(d);
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Speed against error: renders benchmark scenes over ShadingRate x PixelSamples"};
  Config cfg;
  std::string sceneList = "spheres1,spheres100,spheres10000,landscape,teapot,trimesh1m,transparency,figurine,nurbs,hair100k,points1m";
  std::string rates = "4,2,1,0.5,0.25", samples = "1,2,4,8", res = "320x240", out = "speed_vs_error";
  bool quick = false, list = false;
  app.add_option("--scenes", sceneList, "comma-separated scenes (see --list)");
  app.add_flag("--list", list, "list the scenes and exit");
  app.add_option("--rates", rates, "comma-separated ShadingRates (default 4,2,1,0.5,0.25)");
  app.add_option("--samples", samples, "comma-separated PixelSamples per axis (default 1,2,4,8)");
  app.add_flag("--quick", quick, "a small grid: ShadingRate 4,1,0.25 x PixelSamples 1,4");
  app.add_option("--res", res, "image size WxH (default 320x240)");
  app.add_option("--threads", cfg.threads, "reyes --threads (default 1: steadier on a loaded machine)");
  app.add_option("--out", out, "output folder for images, table and plots (default ./speed_vs_error)");
  app.add_option("--ref-rate", cfg.refRate, "ShadingRate of the reference (default 0.0625)");
  app.add_option("--ref-samples", cfg.refSamples, "PixelSamples of the reference (default 16)");
  app.add_flag("--rerender-ref", cfg.rerenderRef, "render references even if a cached one exists");
  app.add_flag("--wall", cfg.useWall, "Pareto front and plot on wall time (default: CPU time)");
  app.add_option("--reyes", cfg.reyes, "the renderer to run");
  CLI11_PARSE(app, argc, argv);

  const std::vector<BenchScene> all = Scenes();
  if (list) {
    for (const BenchScene& s : all)
      std::printf("%-14s %s\n", s.name.c_str(), s.file.empty() ? "(generated)" : s.file.c_str());
    return 0;
  }
  std::vector<double> rateList, sampleList;
  try {
    rateList = ParseList(quick ? "4,1,0.25" : rates);
    sampleList = ParseList(quick ? "1,4" : samples);
  } catch (const CLI::ValidationError& e) {
    std::fprintf(stderr, "speed_vs_error: %s\n", e.what());
    return 2;
  }
  if (std::sscanf(res.c_str(), "%dx%d", &cfg.width, &cfg.height) != 2 || cfg.width < 1 || cfg.height < 1) {
    std::fprintf(stderr, "speed_vs_error: bad --res '%s' (want WxH)\n", res.c_str());
    return 2;
  }
  std::vector<BenchScene> chosen;
  std::stringstream ss(sceneList);
  for (std::string name; std::getline(ss, name, ',');) {
    auto it = std::find_if(all.begin(), all.end(), [&](const BenchScene& s) { return s.name == name; });
    if (it == all.end()) {
      std::fprintf(stderr, "speed_vs_error: unknown scene '%s' (see --list)\n", name.c_str());
      return 2;
    }
    chosen.push_back(*it);
  }
  cfg.out = out;
  std::error_code ec;
  fs::create_directories(cfg.out / "images", ec);
  fs::create_directories(cfg.out / "ref", ec);
  if (ec) {
    std::fprintf(stderr, "speed_vs_error: cannot create %s: %s\n", cfg.out.c_str(), ec.message().c_str());
    return 2;
  }

  // What the reyes command costs before it renders anything.
  std::vector<double> startup;
  for (int i = 0; i < 3; ++i) {
    Run r;
    std::string error;
    if (Execute({cfg.reyes, "--version"}, cfg.out / "startup.log", &r, &error)) startup.push_back(r.cpu);
  }
  std::sort(startup.begin(), startup.end());
  const double startupCpu = startup.empty() ? 0.0 : startup[startup.size() / 2];
  double load[3] = {0, 0, 0};
  getloadavg(load, 3);
  std::ostringstream md;
  md << "# Speed against error\n\n";
  md << "Command: `";
  for (int i = 0; i < argc; ++i) md << (i ? " " : "") << argv[i];
  md << "`  \nImage " << cfg.width << "x" << cfg.height << ", reyes --threads " << cfg.threads << ", "
     << sysconf(_SC_NPROCESSORS_ONLN) << " cores, load average " << Fmt("%.1f", load[0])
     << " at the start (other work on the machine inflates wall time more than CPU time).  \n"
     << "Error: RMS and maximum over R, G, B, A against a reference rendered at ShadingRate " << cfg.refRate
     << ", PixelSamples " << cfg.refSamples << ". Pareto front (P) on " << (cfg.useWall ? "wall" : "CPU")
     << " time against RMS error. Starting the renderer (`reyes --version`) costs " << Fmt("%.2f", startupCpu)
     << " s CPU (median of 3), included in every time below.\n\n";
  const std::string tag = std::to_string(cfg.width) + "x" + std::to_string(cfg.height);
  int failures = 0;
  for (const BenchScene& scene : chosen) {
    std::printf("== %s (%s)\n", scene.name.c_str(), tag.c_str());
    std::fflush(stdout);
    const fs::path body = cfg.out / (scene.name + ".body.rib");
    std::string error;
    if (!WriteBody(scene, cfg, body, &error)) {
      std::fprintf(stderr, "speed_vs_error: %s\n", error.c_str());
      ++failures;
      continue;
    }
    // The reference, and a second one half as fine to show it has converged.
    Run ref, check;
    ref.shadingRate = cfg.refRate;
    ref.pixelSamples = cfg.refSamples;
    check.shadingRate = 2 * cfg.refRate;
    check.pixelSamples = std::max(1, cfg.refSamples * 3 / 4);
    const fs::path refImage = cfg.out / "ref" / (scene.name + "_" + tag + "_" + RunName(ref.shadingRate, ref.pixelSamples) + ".exr");
    const fs::path checkImage =
        cfg.out / "ref" / (scene.name + "_" + tag + "_" + RunName(check.shadingRate, check.pixelSamples) + ".exr");
    bool refOk = true;
    for (auto [run, image] : {std::pair{&ref, refImage}, std::pair{&check, checkImage}}) {
      if (!cfg.rerenderRef && fs::exists(image)) continue;
      std::printf("   reference ShadingRate %g PixelSamples %d ...\n", run->shadingRate, run->pixelSamples);
      std::fflush(stdout);
      if (!Render(cfg, body, image, run, &error)) {
        std::fprintf(stderr, "speed_vs_error: %s: reference: %s\n", scene.name.c_str(), error.c_str());
        refOk = false;
        break;
      }
      std::printf("   ... %.1f s wall, %.1f s CPU, %.0f MB, %llu micropolygons\n", run->wall, run->cpu, run->peakMb,
                  run->micropolygons);
    }
    if (!refOk) {
      ++failures;
      continue;
    }
    imgdiff::DiffOptions diffOptions;
    diffOptions.threshold = 0.01f;
    imgdiff::DiffResult conv;
    if (!imgdiff::CompareFiles(checkImage.string(), refImage.string(), diffOptions, &conv, &error)) {
      std::fprintf(stderr, "speed_vs_error: %s: %s\n", scene.name.c_str(), error.c_str());
      ++failures;
      continue;
    }
    std::vector<Run> runs;
    for (double rate : rateList)
      for (double sampleCount : sampleList) {
        Run r;
        r.shadingRate = rate;
        r.pixelSamples = int(sampleCount);
        const fs::path image = cfg.out / "images" / (scene.name + "_" + tag + "_" + RunName(rate, r.pixelSamples) + ".exr");
        r.ok = Render(cfg, body, image, &r, &error);
        imgdiff::DiffResult d;
        if (r.ok && imgdiff::CompareFiles(image.string(), refImage.string(), diffOptions, &d, &error)) {
          r.rms = d.overall.rms;
          r.max = d.overall.max;
        } else {
          r.ok = false;
          std::fprintf(stderr, "speed_vs_error: %s %s: %s\n", scene.name.c_str(), RunName(rate, r.pixelSamples).c_str(),
                       error.c_str());
          ++failures;
        }
        std::printf("   ShadingRate %-5g PixelSamples %-2d  wall %7.2f s  CPU %7.2f s  peak %7.1f MB  %10llu mpolys  "
                    "RMS %.5f  max %.4f\n",
                    rate, r.pixelSamples, r.wall, r.cpu, r.peakMb, r.micropolygons, r.rms, r.max);
        std::fflush(stdout);
        runs.push_back(r);
      }
    MarkPareto(runs, cfg.useWall);
    double smallest = 1e300;
    for (const Run& r : runs)
      if (r.ok) smallest = std::min(smallest, r.rms);
    const double ratio = smallest > 0 && smallest < 1e300 ? conv.overall.rms / smallest : 0;
    std::printf("   convergence: references %s and %s differ by RMS %.5f (max %.4f), %.2f of the smallest error "
                "measured%s\n",
                RunName(check.shadingRate, check.pixelSamples).c_str(), RunName(ref.shadingRate, ref.pixelSamples).c_str(),
                conv.overall.rms, conv.overall.max, ratio, ratio > 0.25 ? " -- NOT converged enough" : "");
    md << "## " << scene.name << "\n\n";
    md << "Scene: " << (scene.file.empty() ? "generated by `make_bench_rib`" : "`" + scene.file + "`")
       << ". Reference convergence: ShadingRate " << check.shadingRate << " / PixelSamples " << check.pixelSamples
       << " against " << ref.shadingRate << " / " << ref.pixelSamples << " differ by RMS "
       << Fmt("%.5f", conv.overall.rms) << " (max " << Fmt("%.4f", conv.overall.max) << "), "
       << Fmt("%.2f", ratio) << " of the smallest error below"
       << (ratio > 0.25 ? " (**not converged enough**)" : "") << ". Plot: [" << scene.name << "_" << tag << ".svg]("
       << scene.name << "_" << tag << ".svg)\n\n";
    md << "| ShadingRate | PixelSamples | wall s | CPU s | peak MB | micropolygons | RMS error | max error | Pareto |\n"
       << "|---:|---:|---:|---:|---:|---:|---:|---:|:---:|\n";
    for (const Run& r : runs) {
      md << "| " << r.shadingRate << " | " << r.pixelSamples << " | ";
      if (!r.ok) {
        md << "failed | | | | | | |\n";
        continue;
      }
      md << Fmt("%.2f", r.wall) << " | " << Fmt("%.2f", r.cpu) << " | " << Fmt("%.1f", r.peakMb) << " | "
         << r.micropolygons << " | " << Fmt("%.5f", r.rms) << " | " << Fmt("%.4f", r.max) << " | "
         << (r.pareto ? "P" : "") << " |\n";
    }
    md << "\n";
    std::ofstream(cfg.out / (scene.name + "_" + tag + ".svg"))
        << Svg(scene.name + " " + tag + ": RMS error against time", runs, cfg.useWall);
  }
  const fs::path table = cfg.out / "speed_vs_error.md";
  std::ofstream(table) << md.str();
  std::printf("wrote %s and one SVG plot per scene in %s\n", table.c_str(), cfg.out.c_str());
  return failures ? 1 : 0;
}
