// imgdiff A B [--threshold T] [--perceptual] [--json]: compares two images.
// Exit status: 0 same within the threshold, 1 they differ, 2 error (missing
// or unreadable file, different sizes or channel counts, bad usage).

#include <CLI/CLI.hpp>

#include <cstdio>

#include "tools/imgdiff/imgdiff.h"

int main(int argc, char** argv) {
  CLI::App app{"Compares two images: RMS and maximum error, share of pixels over a threshold"};
  std::string a, b;
  imgdiff::DiffOptions options;
  bool json = false;
  app.add_option("A", a, "first image")->required();
  app.add_option("B", b, "second image")->required();
  app.add_option("--threshold", options.threshold, "a value differs when |A - B| exceeds this (default 1e-6)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--perceptual", options.perceptual, "also apply Yee's perceptual metric (first three channels)");
  app.add_flag("--json", json, "print the result as JSON");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  imgdiff::DiffResult result;
  std::string error;
  if (!imgdiff::CompareFiles(a, b, options, &result, &error)) {
    std::fprintf(stderr, "imgdiff: error: %s\n", error.c_str());
    return 2;
  }
  std::string text = json ? imgdiff::FormatJson(result, options) : imgdiff::FormatText(result, options);
  std::fputs(text.c_str(), stdout);
  return result.Same() ? 0 : 1;
}
