#include "rib/writer.h"

#include <charconv>
#include <cmath>

namespace rib {

void AppendFloat(std::string* out, float value) {
  if (std::isnan(value)) value = 0.0f;  // RIB has no NaN; the lexer never makes one
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  if (ec != std::errc()) {
    out->append("0");
    return;
  }
  out->append(buf, static_cast<size_t>(end - buf));
}

void AppendQuoted(std::string* out, std::string_view text) {
  out->push_back('"');
  for (char ch : text) {
    unsigned char c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out->append("\\\"");
        break;
      case '\\':
        out->append("\\\\");
        break;
      case '\n':
        out->append("\\n");
        break;
      case '\t':
        out->append("\\t");
        break;
      case '\r':
        out->append("\\r");
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char oct[5] = {'\\', static_cast<char>('0' + (c >> 6)),
                         static_cast<char>('0' + ((c >> 3) & 7)), static_cast<char>('0' + (c & 7)),
                         0};
          out->append(oct, 4);
        } else {
          out->push_back(ch);
        }
    }
  }
  out->push_back('"');
}

namespace {

void AppendFloats(std::string* out, const std::vector<float>& values) {
  out->push_back('[');
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) out->push_back(' ');
    AppendFloat(out, values[i]);
  }
  out->push_back(']');
}

void AppendInts(std::string* out, const std::vector<int>& values) {
  out->push_back('[');
  char buf[16];
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) out->push_back(' ');
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, values[i]);
    (void)ec;
    out->append(buf, static_cast<size_t>(end - buf));
  }
  out->push_back(']');
}

void AppendStrings(std::string* out, const std::vector<std::string>& values) {
  out->push_back('[');
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) out->push_back(' ');
    AppendQuoted(out, values[i]);
  }
  out->push_back(']');
}

bool IsStructureRecord(const Request& r) {
  if (r.id != RequestId::ArchiveRecord || r.args.size() != 2) return false;
  if (r.args[0].strings.empty() || r.args[0].strings[0] != "structure") return false;
  if (r.args[1].strings.empty()) return false;
  for (char c : r.args[1].strings[0])
    if (c == '\n' || c == '\r' || c == '\0') return false;
  return true;
}

}  // namespace

void AppendRequest(std::string* out, const Request& r) {
  if (IsStructureRecord(r)) {
    out->append("##");
    out->append(r.args[1].strings[0]);
    return;
  }
  out->append(RequestName(r.id));
  for (const Arg& a : r.args) {
    out->push_back(' ');
    switch (a.kind) {
      case Arg::Kind::Float:
        AppendFloat(out, a.floats.empty() ? 0.0f : a.floats[0]);
        break;
      case Arg::Kind::Int: {
        char buf[16];
        auto [end, ec] = std::to_chars(buf, buf + sizeof buf, a.ints.empty() ? 0 : a.ints[0]);
        (void)ec;
        out->append(buf, static_cast<size_t>(end - buf));
        break;
      }
      case Arg::Kind::String:
        AppendQuoted(out, a.strings.empty() ? "" : a.strings[0]);
        break;
      case Arg::Kind::FloatArray:
        AppendFloats(out, a.floats);
        break;
      case Arg::Kind::IntArray:
        AppendInts(out, a.ints);
        break;
      case Arg::Kind::StringArray:
        AppendStrings(out, a.strings);
        break;
    }
  }
  for (const Parameter& p : r.params) {
    out->push_back(' ');
    AppendQuoted(out, p.declared ? p.decl.ToString() + " " + p.name : p.name);
    out->push_back(' ');
    if (p.decl.type == DataType::Integer)
      AppendInts(out, p.ints);
    else if (p.decl.type == DataType::String)
      AppendStrings(out, p.strings);
    else
      AppendFloats(out, p.floats);
  }
}

Writer::~Writer() {
  Flush();
}

void Writer::Handle(const Request& request) {
  std::string& out = text_ ? *text_ : buffer_;
  AppendRequest(&out, request);
  out.push_back('\n');
  if (file_ && buffer_.size() >= (1u << 16)) Flush();
}

void Writer::Flush() {
  if (file_ && !buffer_.empty()) {
    std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
    buffer_.clear();
  }
  if (file_) std::fflush(file_);
}

}  // namespace rib
