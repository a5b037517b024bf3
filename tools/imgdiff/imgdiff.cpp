#include "tools/imgdiff/imgdiff.h"

#include <OpenImageIO/imagebufalgo.h>

#include <cstdio>

namespace imgdiff {
namespace {

ChannelError FromCompare(const std::string& name, const OIIO::ImageBufAlgo::CompareResults& r, double pixels) {
  ChannelError e;
  e.name = name;
  e.rms = r.rms_error;
  e.max = r.maxerror;
  e.maxX = r.maxx;
  e.maxY = r.maxy;
  e.shareOver = pixels > 0 ? double(r.nfail) / pixels : 0.0;
  return e;
}

// CompareResults::error only says that some value exceeded the threshold;
// real failures are reported through OIIO's error queue.
bool Failed(std::string* error) {
  std::string why = OIIO::geterror();
  if (why.empty()) return false;
  *error = "comparison failed: " + why;
  return true;
}

void AppendJsonError(std::string* out, const ChannelError& e) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "{\"name\": \"%s\", \"rms\": %.9g, \"max\": %.9g, \"max_x\": %d, \"max_y\": %d, "
                "\"share_over\": %.9g}",
                e.name.c_str(), e.rms, e.max, e.maxX, e.maxY, e.shareOver);
  *out += buf;
}

}  // namespace

bool DiffResult::Same() const {
  return overall.shareOver == 0.0 && (!perceptualRun || perceptualFailPixels == 0);
}

bool ReadImage(const std::string& path, OIIO::ImageBuf* image, std::string* error) {
  *image = OIIO::ImageBuf(path);
  if (!image->read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    std::string why = image->geterror();
    *error = path + ": cannot read image" + (why.empty() ? "" : ": " + why);
    return false;
  }
  return true;
}

bool Compare(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, const DiffOptions& options,
             DiffResult* result, std::string* error) {
  const OIIO::ImageSpec& sa = a.spec();
  const OIIO::ImageSpec& sb = b.spec();
  if (sa.width != sb.width || sa.height != sb.height) {
    *error = "images differ in size: " + std::to_string(sa.width) + "x" + std::to_string(sa.height) +
             " against " + std::to_string(sb.width) + "x" + std::to_string(sb.height);
    return false;
  }
  if (sa.nchannels != sb.nchannels) {
    *error = "images differ in channel count: " + std::to_string(sa.nchannels) + " against " +
             std::to_string(sb.nchannels);
    return false;
  }
  if (sa.width <= 0 || sa.height <= 0 || sa.nchannels <= 0) {
    *error = "images are empty";
    return false;
  }
  // Compare pixel (x, y) of A with pixel (x, y) of B whatever their origins.
  OIIO::ImageBuf ca = a, cb = b;
  ca.set_origin(0, 0);
  cb.set_origin(0, 0);
  const float t = options.threshold;
  const double pixels = double(sa.width) * double(sa.height);
  DiffResult r;
  r.width = sa.width;
  r.height = sa.height;
  for (int c = 0; c < sa.nchannels; ++c) {
    OIIO::ROI roi(0, sa.width, 0, sa.height, 0, 1, c, c + 1);
    OIIO::ImageBufAlgo::CompareResults cr = OIIO::ImageBufAlgo::compare(ca, cb, t, t, roi);
    if (Failed(error)) return false;
    std::string name = c < int(sa.channelnames.size()) ? sa.channelnames[c] : "ch" + std::to_string(c);
    r.channels.push_back(FromCompare(name, cr, pixels));
  }
  OIIO::ImageBufAlgo::CompareResults all = OIIO::ImageBufAlgo::compare(ca, cb, t, t);
  if (Failed(error)) return false;
  r.overall = FromCompare("all", all, pixels);
  // A pixel is over the threshold when any of its channels is: compare the
  // per-pixel largest channel error against zero.
  OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(ca, cb);
  OIIO::ImageBuf worst = OIIO::ImageBufAlgo::maxchan(diff);
  OIIO::ImageBuf zero(worst.spec());
  OIIO::ImageBufAlgo::zero(zero);
  OIIO::ImageBufAlgo::CompareResults pix = OIIO::ImageBufAlgo::compare(worst, zero, t, t);
  if (diff.has_error() || worst.has_error()) {
    *error = "comparison failed: " + diff.geterror() + worst.geterror();
    return false;
  }
  if (Failed(error)) return false;
  r.overall.shareOver = double(pix.nfail) / pixels;
  if (options.perceptual) {
    if (sa.nchannels < 3) {
      *error = "the perceptual metric needs three colour channels; the images have " +
               std::to_string(sa.nchannels);
      return false;
    }
    OIIO::ImageBufAlgo::CompareResults yee;
    int failed = OIIO::ImageBufAlgo::compare_Yee(ca, cb, yee);
    if (Failed(error)) return false;
    r.perceptualRun = true;
    r.perceptualFailPixels = failed;
  }
  *result = r;
  return true;
}

bool CompareFiles(const std::string& pathA, const std::string& pathB, const DiffOptions& options,
                  DiffResult* result, std::string* error) {
  OIIO::ImageBuf a, b;
  if (!ReadImage(pathA, &a, error) || !ReadImage(pathB, &b, error)) return false;
  return Compare(a, b, options, result, error);
}

std::string FormatText(const DiffResult& r, const DiffOptions& options) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%dx%d, threshold %g\n%-8s %12s %12s %12s %14s\n", r.width, r.height,
                double(options.threshold), "channel", "rms", "max", "at", "share > thr");
  out += buf;
  auto row = [&](const ChannelError& e) {
    char at[32];
    std::snprintf(at, sizeof at, "%d,%d", e.maxX, e.maxY);
    std::snprintf(buf, sizeof buf, "%-8s %12.6g %12.6g %12s %13.4f%%\n", e.name.c_str(), e.rms, e.max, at,
                  100.0 * e.shareOver);
    out += buf;
  };
  for (const ChannelError& e : r.channels) row(e);
  row(r.overall);
  if (r.perceptualRun) {
    std::snprintf(buf, sizeof buf, "perceptual (Yee): %ld pixels differ visibly\n", r.perceptualFailPixels);
    out += buf;
  }
  out += r.Same() ? "same within threshold\n" : "images differ\n";
  return out;
}

std::string FormatJson(const DiffResult& r, const DiffOptions& options) {
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf, "{\"width\": %d, \"height\": %d, \"threshold\": %.9g, \"channels\": [", r.width,
                r.height, double(options.threshold));
  out += buf;
  for (std::size_t i = 0; i < r.channels.size(); ++i) {
    if (i) out += ", ";
    AppendJsonError(&out, r.channels[i]);
  }
  out += "], \"overall\": ";
  AppendJsonError(&out, r.overall);
  if (r.perceptualRun) {
    std::snprintf(buf, sizeof buf, ", \"perceptual_fail_pixels\": %ld", r.perceptualFailPixels);
    out += buf;
  }
  out += r.Same() ? ", \"same\": true}\n" : ", \"same\": false}\n";
  return out;
}

}  // namespace imgdiff
