#include "rib/source.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace rib {

size_t StringSource::Read(char* dst, size_t size) {
  size_t n = std::min(size, text_.size() - pos_);
  std::memcpy(dst, text_.data() + pos_, n);
  pos_ += n;
  return n;
}

FileSource::FileSource(const std::string& path) {
  if (path == "-") {
    fd_ = 0;
  } else {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) {
      error_ = std::strerror(errno);
      return;
    }
    ownsFd_ = true;
  }
  // Peek at the first bytes to detect gzip; they stay in input_ for Read.
  while (inputEnd_ < 2 && FillInput()) {
  }
  gzip_ = inputEnd_ >= 2 && input_[0] == 0x1f && input_[1] == 0x8b;
  if (gzip_) {
    if (inflateInit2(&zs_, 16 + MAX_WBITS) != Z_OK) {
      error_ = "cannot initialise zlib";
      gzip_ = false;
      rawEof_ = true;
      inputPos_ = inputEnd_;
    } else {
      zsInit_ = true;
    }
  }
}

FileSource::~FileSource() {
  if (zsInit_) inflateEnd(&zs_);
  if (ownsFd_) ::close(fd_);
}

bool FileSource::FillInput() {
  if (rawEof_) return false;
  if (inputPos_ > 0 && inputPos_ == inputEnd_) inputPos_ = inputEnd_ = 0;
  if (inputEnd_ == kInputSize) return true;
  for (;;) {
    ssize_t n = ::read(fd_, input_.get() + inputEnd_, kInputSize - inputEnd_);
    if (n > 0) {
      inputEnd_ += static_cast<size_t>(n);
      return true;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) error_ = std::strerror(errno);
    rawEof_ = true;
    return false;
  }
}

size_t FileSource::ReadRaw(char* dst, size_t size) {
  size_t total = 0;
  while (total < size) {
    if (inputPos_ < inputEnd_) {
      size_t n = std::min(size - total, inputEnd_ - inputPos_);
      std::memcpy(dst + total, input_.get() + inputPos_, n);
      inputPos_ += n;
      total += n;
      continue;
    }
    if (rawEof_) break;
    // Large reads go straight to the destination.
    ssize_t n = ::read(fd_, dst + total, size - total);
    if (n > 0) {
      total += static_cast<size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      if (n < 0) error_ = std::strerror(errno);
      rawEof_ = true;
    }
  }
  return total;
}

size_t FileSource::Inflate(char* dst, size_t size) {
  size_t total = 0;
  while (total < size && !streamEnded_) {
    if (inputPos_ == inputEnd_ && !FillInput()) {
      if (error_.empty()) error_ = "truncated gzip data";
      streamEnded_ = true;
      break;
    }
    zs_.next_in = input_.get() + inputPos_;
    zs_.avail_in = static_cast<uInt>(inputEnd_ - inputPos_);
    zs_.next_out = reinterpret_cast<Bytef*>(dst + total);
    zs_.avail_out = static_cast<uInt>(std::min<size_t>(size - total, 1u << 30));
    uInt before = zs_.avail_out;
    int rc = inflate(&zs_, Z_NO_FLUSH);
    total += before - zs_.avail_out;
    inputPos_ = inputEnd_ - zs_.avail_in;
    if (rc == Z_STREAM_END) {
      // Concatenated members continue; anything else ends the stream.
      while (inputPos_ == inputEnd_ && FillInput()) {
      }
      if (inputPos_ < inputEnd_ && input_[inputPos_] == 0x1f) {
        inflateReset(&zs_);
      } else {
        streamEnded_ = true;
      }
    } else if (rc == Z_BUF_ERROR) {
      // Needs more input; loop refills (or reports truncation at EOF).
      if (inputPos_ < inputEnd_) {
        error_ = "corrupt gzip data";
        streamEnded_ = true;
      }
    } else if (rc != Z_OK) {
      error_ = zs_.msg ? std::string("corrupt gzip data: ") + zs_.msg : "corrupt gzip data";
      streamEnded_ = true;
    }
  }
  return total;
}

size_t FileSource::Read(char* dst, size_t size) {
  if (fd_ < 0 || size == 0) return 0;
  return gzip_ ? Inflate(dst, size) : ReadRaw(dst, size);
}

}  // namespace rib
