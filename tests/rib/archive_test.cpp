// Tests of archives (inline and in files), gzip input, search paths and
// reading files and stdin.

#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "rib/searchpath.h"
#include "rib_test_util.h"

namespace rib {
namespace {

using test::Parse;
using test::ParseResult;
using test::RecordingTarget;

namespace fs = std::filesystem;

// A fresh temporary directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "ribtestXXXXXX").string();
    char* made = ::mkdtemp(tmpl.data());
    path_ = made ? made : tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string Write(const std::string& name, const std::string& text) const {
    std::string full = path_ + "/" + name;
    fs::create_directories(fs::path(full).parent_path());
    std::ofstream(full, std::ios::binary) << text;
    return full;
  }
  const std::string& Path() const { return path_; }

 private:
  std::string path_;
};

void WriteGzip(const std::string& path, const std::string& text) {
  gzFile f = gzopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(gzwrite(f, text.data(), static_cast<unsigned>(text.size())),
            static_cast<int>(text.size()));
  gzclose(f);
}

std::vector<RequestId> Ids(const std::vector<Request>& requests) {
  std::vector<RequestId> ids;
  for (const Request& r : requests) ids.push_back(r.id);
  return ids;
}

struct FileParse {
  bool ok;
  std::vector<Request> requests;
  std::vector<std::string> diagnostics;
};

FileParse ParseFile(const std::string& path, ParseOptions options = {}) {
  RecordingTarget target;
  CollectingSink sink;
  Parser parser(target, sink, options);
  FileParse r;
  r.ok = parser.ParseFile(path);
  r.requests = std::move(target.requests);
  r.diagnostics = sink.lines;
  return r;
}

TEST(Archives, InlineArchiveIsRecordedThenReplayed) {
  ParseResult r = Parse(
      "ArchiveBegin \"box\"\nSphere 1 -1 1 360\nTranslate 1 0 0\nArchiveEnd\n"
      "WorldBegin\nReadArchive \"box\"\nReadArchive \"box\"\nWorldEnd");
  ASSERT_TRUE(r.ok) << r.diagnostics[0];
  EXPECT_EQ(Ids(r.requests),
            (std::vector<RequestId>{RequestId::WorldBegin, RequestId::Sphere, RequestId::Translate,
                                    RequestId::Sphere, RequestId::Translate, RequestId::WorldEnd}));
  // Replayed requests keep the location where they were written.
  EXPECT_EQ(r.requests[1].loc.line, 2);
  EXPECT_EQ(r.requests[3].loc.line, 2);
}

TEST(Archives, InlineArchiveWithDeclareAndNesting) {
  ParseResult r = Parse(
      "ArchiveBegin \"outer\"\nDeclare \"k\" \"uniform float\"\n"
      "ArchiveBegin \"inner\"\nSurface \"s\" \"k\" 2\nArchiveEnd\n"
      "ReadArchive \"inner\"\nArchiveEnd\nReadArchive \"outer\"\nReadArchive \"inner\"");
  ASSERT_TRUE(r.ok) << r.diagnostics[0];
  EXPECT_EQ(Ids(r.requests),
            (std::vector<RequestId>{RequestId::Declare, RequestId::Surface, RequestId::Surface}));
  EXPECT_EQ(r.requests[1].params.at(0).floats, std::vector<float>{2.0f});
}

// An inline archive is read again where it is replayed: a parameter
// without a declaration when the archive was recorded is typed by the
// declaration in force at the replay, as the same text read there would be
// (so the canonical RIB of a render reads back the same); one whose values
// no longer fit is dropped with an error at its line.
TEST(Archives, ReplayTypesNamesDeclaredSinceTheArchiveWasRecorded) {
  ParseResult r = Parse(
      "ArchiveBegin \"a\"\nSurface \"s\" \"n\" 2 \"w\" \"x\"\nArchiveEnd\n"
      "ReadArchive \"a\"\nDeclare \"n\" \"uniform integer\"\nReadArchive \"a\"\n"
      "Declare \"w\" \"uniform float\"\nReadArchive \"a\"");
  EXPECT_EQ(Ids(r.requests), (std::vector<RequestId>{RequestId::Surface, RequestId::Declare, RequestId::Surface,
                                                     RequestId::Declare}));
  ASSERT_EQ(r.requests.size(), 4u);
  // First replay: neither name declared; the values as written.
  ASSERT_EQ(r.requests[0].params.size(), 2u);
  EXPECT_FALSE(r.requests[0].params[0].declared);
  EXPECT_EQ(r.requests[0].params[0].floats, std::vector<float>{2.0f});
  // Second: "n" is an integer now.
  const Parameter& n = r.requests[2].params.at(0);
  EXPECT_TRUE(n.declared);
  EXPECT_EQ(n.decl.type, DataType::Integer);
  EXPECT_EQ(n.ints, std::vector<int>{2});
  EXPECT_TRUE(n.floats.empty());
  EXPECT_FALSE(r.requests[2].params.at(1).declared);
  // Third: "w" is a float now, and "x" is no number: the request is dropped.
  EXPECT_EQ(r.errors, 1);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_NE(r.diagnostics[0].find("test.rib:2"), std::string::npos) << r.diagnostics[0];
  EXPECT_NE(r.diagnostics[0].find("'w' expects numbers"), std::string::npos) << r.diagnostics[0];
}

TEST(Archives, InlineArchiveCountsUseTheBasisAtReplay) {
  std::string zeros = "[";
  for (int i = 0; i < 72; ++i) zeros += " 0";
  zeros += "]";
  ParseResult r = Parse(
      "ArchiveBegin \"m\"\nPatchMesh \"bicubic\" 6 \"nonperiodic\" 4 "
      "\"nonperiodic\" \"P\" " +
      zeros +
      "\nArchiveEnd\n"
      "Basis \"b-spline\" 1 \"b-spline\" 1\nReadArchive \"m\"");
  EXPECT_TRUE(r.ok) << r.diagnostics[0];
  EXPECT_EQ(r.requests.size(), 2u);
}

TEST(Archives, UnclosedArchiveBeginAndStrayArchiveEnd) {
  ParseResult r = Parse("ArchiveEnd\nArchiveBegin \"open\"\nSphere 1 -1 1 360\n");
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:1: error: ArchiveEnd without ArchiveBegin");
  EXPECT_EQ(r.diagnostics[1], "test.rib:2: error: ArchiveBegin 'open' has no ArchiveEnd");
  EXPECT_TRUE(r.requests.empty());
}

TEST(Archives, SelfIncludingInlineArchive) {
  ParseResult r = Parse(
      "ArchiveBegin \"loop\"\nSphere 1 -1 1 360\nReadArchive \"loop\"\nArchiveEnd\n"
      "ReadArchive \"loop\"");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0], "test.rib:3: error: ReadArchive 'loop': archive includes itself");
  EXPECT_EQ(r.requests.size(), 1u);
}

TEST(Archives, FileArchiveFromThePathAndTheIncludingDirectory) {
  TempDir dir;
  dir.Write("sub/part.rib", "Sphere 1 -1 1 360\nReadArchive \"leaf.rib\"\n");
  dir.Write("sub/leaf.rib", "Disk 0 1 360\n");
  std::string main = dir.Write("main.rib", "WorldBegin\nReadArchive \"sub/part.rib\"\nWorldEnd\n");
  // "sub/part.rib" is found next to main.rib; "leaf.rib" next to part.rib.
  FileParse r = ParseFile(main);
  ASSERT_TRUE(r.ok) << r.diagnostics[0];
  EXPECT_EQ(Ids(r.requests), (std::vector<RequestId>{RequestId::WorldBegin, RequestId::Sphere,
                                                     RequestId::Disk, RequestId::WorldEnd}));
  EXPECT_EQ(r.requests[1].loc.FileName(), dir.Path() + "/sub/part.rib");
  EXPECT_EQ(r.requests[2].loc.FileName(), dir.Path() + "/sub/leaf.rib");
  EXPECT_EQ(r.requests[2].loc.line, 1);
  EXPECT_EQ(r.requests[3].loc.line, 3);
}

TEST(Archives, AbsoluteArchiveName) {
  TempDir dir;
  std::string part = dir.Write("abs.rib", "Cone 1 1 360\n");
  ParseResult r = Parse("ReadArchive \"" + part + "\"");
  ASSERT_TRUE(r.ok) << r.diagnostics[0];
  EXPECT_EQ(Ids(r.requests), std::vector<RequestId>{RequestId::Cone});
}

TEST(Archives, SearchPathOptionFindsArchives) {
  TempDir dir;
  dir.Write("lib1/a.rib", "Sphere 1 -1 1 360\n");
  dir.Write("lib2/b.rib", "Disk 0 1 360\n");
  std::string main = dir.Write("main.rib", "Option \"searchpath\" \"archive\" [\"" + dir.Path() +
                                               "/lib1\"]\n"
                                               "ReadArchive \"a.rib\"\n"
                                               "Option \"searchpath\" \"archive\" \"" +
                                               dir.Path() +
                                               "/lib2:&\"\n"
                                               "ReadArchive \"b.rib\"\nReadArchive \"a.rib\"\n");
  RecordingTarget target;
  CollectingSink sink;
  Parser parser(target, sink);
  ASSERT_TRUE(parser.ParseFile(main)) << sink.lines[0];
  EXPECT_EQ(Ids(target.requests),
            (std::vector<RequestId>{RequestId::Option, RequestId::Sphere, RequestId::Option,
                                    RequestId::Disk, RequestId::Sphere}));
  EXPECT_EQ(parser.ArchivePath(),
            (std::vector<std::string>{dir.Path() + "/lib2", dir.Path() + "/lib1"}));
}

TEST(Archives, SearchPathDefaultIsTheOptionsPath) {
  RecordingTarget target;
  CollectingSink sink;
  ParseOptions options;
  options.archivePath = {"/base1", "/base2"};
  Parser parser(target, sink, options);
  ASSERT_TRUE(parser.ParseString("Option \"searchpath\" \"archive\" \"/x:@\"", "p.rib"));
  EXPECT_EQ(parser.ArchivePath(), (std::vector<std::string>{"/x", "/base1", "/base2"}));
  ASSERT_TRUE(parser.ParseString("Option \"searchpath\" \"archive\" \"&:/y\"", "p.rib"));
  EXPECT_EQ(parser.ArchivePath(), (std::vector<std::string>{"/x", "/base1", "/base2", "/y"}));
  // Other search paths leave the archive path alone; the option still reaches the target.
  ASSERT_TRUE(parser.ParseString("Option \"searchpath\" \"shader\" \"/shaders\"", "p.rib"));
  EXPECT_EQ(parser.ArchivePath().size(), 4u);
  EXPECT_EQ(target.requests.size(), 3u);
}

TEST(SearchPath, ExpandRules) {
  EXPECT_EQ(ExpandSearchPath("a:b", "old", "def"), "a:b");
  EXPECT_EQ(ExpandSearchPath("a:&", "p1:p2", "def"), "a:p1:p2");
  EXPECT_EQ(ExpandSearchPath("@:x", "old", "d1:d2"), "d1:d2:x");
  EXPECT_EQ(ExpandSearchPath("&:@", "", "d"), "d");
  EXPECT_EQ(ExpandSearchPath("::a::", "o", "d"), "a");
  EXPECT_EQ(ExpandSearchPath("&&:b", "o", "d"), "&&:b");  // only a whole entry is special
  EXPECT_EQ(SplitSearchPath("a::b:"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(JoinSearchPath({"a", "b"}), "a:b");
}

TEST(Archives, MissingArchiveNamesFileAndLine) {
  ParseResult r = Parse("WorldBegin\nReadArchive \"no/such/archive.rib\"\nWorldEnd");
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0],
            "test.rib:2: error: ReadArchive: cannot find archive 'no/such/archive.rib'");
  EXPECT_EQ(r.requests.size(), 2u);
}

TEST(Archives, SelfIncludingFile) {
  TempDir dir;
  std::string a = dir.Write("a.rib", "Sphere 1 -1 1 360\nReadArchive \"b.rib\"\n");
  dir.Write("b.rib", "Disk 0 1 360\nReadArchive \"a.rib\"\n");
  FileParse r = ParseFile(a);
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0],
            dir.Path() + "/b.rib:2: error: ReadArchive 'a.rib': archive includes itself");
  EXPECT_EQ(Ids(r.requests), (std::vector<RequestId>{RequestId::Sphere, RequestId::Disk}));
}

TEST(Archives, DepthLimit) {
  TempDir dir;
  // Each archive reads the next one: 0 -> 1 -> ... -> 9.
  for (int i = 0; i < 10; ++i)
    dir.Write("d" + std::to_string(i) + ".rib",
              "Sphere 1 -1 1 360\n" +
                  (i < 9 ? "ReadArchive \"d" + std::to_string(i + 1) + ".rib\"\n" : std::string()));
  ParseOptions options;
  options.maxArchiveDepth = 4;
  FileParse r = ParseFile(dir.Path() + "/d0.rib", options);
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0], dir.Path() +
                                  "/d4.rib:2: error: ReadArchive 'd5.rib': archives nested "
                                  "deeper than 4");
  EXPECT_EQ(r.requests.size(), 5u);  // d0 .. d4
  options.maxArchiveDepth = 32;
  r = ParseFile(dir.Path() + "/d0.rib", options);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.requests.size(), 10u);
}

TEST(Archives, InlineDepthLimit) {
  // a0 holds a sphere; each a<i> reads a<i-1>. Each archive takes 3 lines.
  std::string text = "ArchiveBegin \"a0\"\nSphere 1 -1 1 360\nArchiveEnd\n";
  for (int i = 1; i < 6; ++i)
    text += "ArchiveBegin \"a" + std::to_string(i) + "\"\nReadArchive \"a" + std::to_string(i - 1) +
            "\"\nArchiveEnd\n";
  text += "ReadArchive \"a5\"\n";
  ParseOptions options;
  options.maxArchiveDepth = 3;
  ParseResult r = Parse(text, options);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0],
            "test.rib:11: error: ReadArchive 'a2': archives nested deeper than 3");
  EXPECT_TRUE(r.requests.empty());
  options.maxArchiveDepth = 6;
  r = Parse(text, options);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(Ids(r.requests), std::vector<RequestId>{RequestId::Sphere});
}

TEST(Archives, NoExpandPassesArchiveRequestsThrough) {
  ParseOptions options;
  options.expandArchives = false;
  ParseResult r =
      Parse("ArchiveBegin \"x\"\nSphere 1 -1 1 360\nArchiveEnd\nReadArchive \"x\"", options);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(Ids(r.requests),
            (std::vector<RequestId>{RequestId::ArchiveBegin, RequestId::Sphere,
                                    RequestId::ArchiveEnd, RequestId::ReadArchive}));
}

TEST(Gzip, CompressedFilesAreReadTransparently) {
  TempDir dir;
  std::string text;
  for (int i = 0; i < 5000; ++i)
    text += "Translate " + std::to_string(i) + " 0 0\nSphere 1 -1 1 360 \"Kd\" 0.5\n";
  WriteGzip(dir.Path() + "/scene.rib.gz", text);
  FileParse r = ParseFile(dir.Path() + "/scene.rib.gz");
  ASSERT_TRUE(r.ok) << r.diagnostics[0];
  ASSERT_EQ(r.requests.size(), 10000u);
  EXPECT_EQ(r.requests[9998].F(0), 4999.0f);
  EXPECT_EQ(r.requests[9999].loc.line, 10000);
  // The same through a tiny buffer.
  ParseOptions small;
  small.bufferSize = 64;
  EXPECT_EQ(ParseFile(dir.Path() + "/scene.rib.gz", small).requests.size(), 10000u);
}

TEST(Gzip, CompressedArchive) {
  TempDir dir;
  WriteGzip(dir.Path() + "/part.zrib", "Disk 0 1 360\n");
  std::string main = dir.Write("main.rib", "ReadArchive \"part.zrib\"\n");
  FileParse r = ParseFile(main);
  ASSERT_TRUE(r.ok) << r.diagnostics[0];
  EXPECT_EQ(Ids(r.requests), std::vector<RequestId>{RequestId::Disk});
}

bool Mentions(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& line : lines)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

TEST(Gzip, TruncatedAndCorruptDataAreErrors) {
  TempDir dir;
  std::string text(20000, ' ');
  text += "WorldBegin\n";
  WriteGzip(dir.Path() + "/full.gz", text);
  std::ifstream in(dir.Path() + "/full.gz", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  dir.Write("cut.gz", bytes.substr(0, bytes.size() / 2));
  FileParse r = ParseFile(dir.Path() + "/cut.gz");
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(Mentions(r.diagnostics, "error: read error: truncated gzip data"));
  std::string corrupt = bytes;
  for (size_t i = 12; i < corrupt.size() - 8; ++i) corrupt[i] = static_cast<char>(0xA5 ^ i);
  dir.Write("bad.gz", corrupt);
  r = ParseFile(dir.Path() + "/bad.gz");
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(Mentions(r.diagnostics, "error: read error: corrupt gzip data"));
}

TEST(Files, PlainFileAndLines) {
  TempDir dir;
  std::string path = dir.Write("plain.rib", "# header\nWorldBegin\n\nWorldEnd\n");
  FileParse r = ParseFile(path);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.requests.size(), 2u);
  EXPECT_EQ(r.requests[1].loc.line, 4);
  EXPECT_EQ(r.requests[1].loc.FileName(), path);
}

}  // namespace
}  // namespace rib

namespace rib {
namespace {

TEST(Archives, ReplayLimitStopsExponentialArchives) {
  // Each archive reads the previous one twice: 2^20 spheres if unbounded.
  std::string text = "ArchiveBegin \"a0\"\nSphere 1 -1 1 360\nArchiveEnd\n";
  for (int i = 1; i <= 20; ++i)
    text += "ArchiveBegin \"a" + std::to_string(i) + "\"\nReadArchive \"a" + std::to_string(i - 1) +
            "\"\nReadArchive \"a" + std::to_string(i - 1) + "\"\nArchiveEnd\n";
  text += "ReadArchive \"a20\"\n";
  ParseOptions options;
  options.maxReplayedRequests = 1000;
  test::ParseResult r = test::Parse(text, options);
  EXPECT_FALSE(r.ok);
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_NE(r.diagnostics[0].find("error: ReadArchive 'a"), std::string::npos) << r.diagnostics[0];
  EXPECT_NE(r.diagnostics[0].find("more than 1000 requests replayed"), std::string::npos);
  EXPECT_LT(r.requests.size(), 1000u);
}

// A target that expands Procedural "DelayedReadArchive" by parsing the file
// from inside Handle, as the graphics state may do.
class ExpandingTarget : public Target {
 public:
  Parser* parser = nullptr;
  std::vector<std::pair<RequestId, int>> seen;  // id and location line
  void Handle(const Request& r) override {
    seen.emplace_back(r.id, r.loc.line);
    if (r.id == RequestId::Procedural) {
      std::string file = r.args[1].strings.at(0);
      parser->ParseFile(file);
      // The request being handled is intact after the nested parse.
      seen.emplace_back(r.id, static_cast<int>(r.args[2].floats.size()));
    }
  }
};

TEST(Parser, NestedParseFromInsideHandle) {
  TempDir dir;
  std::string inner = dir.Write("inner.rib", "Sphere 1 -1 1 360\nDisk 0 1 360\n");
  CollectingSink sink;
  ExpandingTarget target;
  Parser parser(target, sink);
  target.parser = &parser;
  ASSERT_TRUE(parser.ParseString("WorldBegin\nProcedural \"DelayedReadArchive\" [\"" + inner +
                                     "\"] [-1 1 -1 1 -1 1]\n## after\nWorldEnd",
                                 "outer.rib"))
      << sink.lines[0];
  using P = std::pair<RequestId, int>;
  EXPECT_EQ(target.seen, (std::vector<P>{{RequestId::WorldBegin, 1},
                                         {RequestId::Procedural, 2},
                                         {RequestId::Sphere, 1},
                                         {RequestId::Disk, 2},
                                         {RequestId::Procedural, 6},
                                         {RequestId::WorldEnd, 4}}));
}

TEST(Files, GzipOnStandardInput) {
  TempDir dir;
  WriteGzip(dir.Path() + "/in.rib.gz", "WorldBegin\nSphere 1 -1 1 360\nWorldEnd\n");
  int saved = ::dup(0);
  ASSERT_GE(saved, 0);
  std::FILE* in = std::fopen((dir.Path() + "/in.rib.gz").c_str(), "rb");
  ASSERT_NE(in, nullptr);
  ::dup2(::fileno(in), 0);
  FileParse r = ParseFile("-");
  ::dup2(saved, 0);
  ::close(saved);
  std::fclose(in);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.requests.size(), 3u);
  EXPECT_EQ(r.requests[1].id, RequestId::Sphere);
  EXPECT_EQ(r.requests[1].loc.FileName(), "<stdin>");
  EXPECT_EQ(r.requests[1].loc.line, 2);
}

}  // namespace
}  // namespace rib
