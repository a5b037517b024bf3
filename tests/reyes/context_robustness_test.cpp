// Random requests with random arguments: the Context must report, never crash.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tests/reyes/request_builder.h"

namespace reyes {
namespace {

rib::Arg RandomArg(std::mt19937& rng) {
  static const float kFloats[] = {0.0f, 1.0f, -1.0f, 0.5f, 90.0f, 360.0f, 1e30f, -1e30f,
                                  std::numeric_limits<float>::quiet_NaN(),
                                  std::numeric_limits<float>::infinity(), 1e-30f, 16.0f};
  static const char* kStrings[] = {"",       "world",  "camera", "perspective", "+a.exr",
                                   "bezier", "smooth", "outside", "nosuch",     "1",
                                   "NDC",    "raster", "screen", "orthographic"};
  std::uniform_int_distribution<int> pick(0, 99);
  rib::Arg a;
  int kind = pick(rng) % 6;
  a.kind = static_cast<rib::Arg::Kind>(kind);
  int count = kind >= 3 ? pick(rng) % 20 : 1;
  for (int i = 0; i < count; ++i) {
    switch (a.kind) {
      case rib::Arg::Kind::Float:
      case rib::Arg::Kind::FloatArray: a.floats.push_back(kFloats[pick(rng) % 12]); break;
      case rib::Arg::Kind::Int:
      case rib::Arg::Kind::IntArray:
        a.ints.push_back(pick(rng) % 2 ? pick(rng) % 5 - 1 : std::numeric_limits<int>::max());
        break;
      case rib::Arg::Kind::String:
      case rib::Arg::Kind::StringArray: a.strings.push_back(kStrings[pick(rng) % 14]); break;
    }
  }
  return a;
}

TEST(ContextRobustness, RandomRequestsNeverCrash) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> pick(0, 999);
  const int requestCount = static_cast<int>(rib::RequestId::Count);
  for (int round = 0; round < 20; ++round) {
    testing::Harness h;
    for (int i = 0; i < 3000; ++i) {
      rib::Request r;
      r.id = static_cast<rib::RequestId>(pick(rng) % requestCount);
      r.loc.file = testing::TestFile();
      r.loc.line = i + 1;
      size_t signatureLength = rib::RequestSignature(r.id).size();
      size_t argCount = pick(rng) % 4 == 0 ? pick(rng) % (signatureLength + 2) : signatureLength;
      for (size_t k = 0; k < argCount; ++k) r.args.push_back(RandomArg(rng));
      if (pick(rng) % 3 == 0) r.params.push_back(testing::FloatParam("fov", {45}));
      h.context.Handle(r);
    }
    // Whatever came before, a well-formed scene still renders into a Scene
    // once the stream has ended (Finish closes the IfBegin blocks left open:
    // a branch not taken would hold the rest of the stream).
    h.context.Finish();
    size_t before = h.scenes.size();
    h.context.Handle(testing::Make("WorldEnd"));
    h.context.Handle(testing::Make("FrameEnd"));
    h.context.Handle(testing::Make("WorldBegin"));
    h.context.Handle(testing::Make("Sphere", {testing::F(1), testing::F(-1), testing::F(1),
                                              testing::F(360)}));
    h.context.Handle(testing::Make("WorldEnd"));
    EXPECT_GT(h.scenes.size(), before) << h.LastLine();
  }
}

}  // namespace
}  // namespace reyes
