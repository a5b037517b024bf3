#pragma once
// Byte sources the RIB lexer reads from: a file or stdin (plain or gzip,
// detected by its magic bytes) and an in-memory string.

#include <zlib.h>

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace rib {

/// A stream of bytes read in blocks; the lexer pulls from it.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  /// Reads up to `size` bytes into `dst`; returns 0 only at the end of data.
  virtual size_t Read(char* dst, size_t size) = 0;
  /// Bytes left when known in advance (0 if unknown); lets a reader size its buffer.
  virtual size_t SizeHint() const { return 0; }
  /// Non-empty after a read or decompression failure; describes it.
  const std::string& ErrorMessage() const { return error_; }

 protected:
  std::string error_;
};

/// Reads an in-memory string (not copied: it must outlive the source).
class StringSource : public ByteSource {
 public:
  explicit StringSource(std::string_view text) : text_(text) {}
  /// Copies the next bytes of the string.
  size_t Read(char* dst, size_t size) override;
  size_t SizeHint() const override { return text_.size() - pos_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
};

/// Reads a file descriptor, inflating it when it starts with the gzip magic.
class FileSource : public ByteSource {
 public:
  /// Opens `path` ("-" is stdin); check IsOpen() / ErrorMessage() afterwards.
  explicit FileSource(const std::string& path);
  ~FileSource() override;
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  /// True when the file could be opened.
  bool IsOpen() const { return fd_ >= 0; }
  /// Reads (and inflates) the next bytes of the file.
  size_t Read(char* dst, size_t size) override;

 private:
  size_t ReadRaw(char* dst, size_t size);
  bool FillInput();
  size_t Inflate(char* dst, size_t size);

  int fd_ = -1;
  bool ownsFd_ = false;
  bool gzip_ = false;
  bool rawEof_ = false;
  bool streamEnded_ = false;
  // Raw bytes not yet consumed. Left uninitialised: a short RIB touches
  // only the pages it reads into (each page first touched costs a fault).
  static constexpr size_t kInputSize = size_t(1) << 18;
  std::unique_ptr<unsigned char[]> input_{new unsigned char[kInputSize]};
  size_t inputPos_ = 0;
  size_t inputEnd_ = 0;
  z_stream zs_{};
  bool zsInit_ = false;
};

}  // namespace rib
