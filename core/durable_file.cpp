#include "core/durable_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/errors.h"

namespace wedge {

namespace {

constexpr size_t kBufferBytes = size_t{1} << 20;

[[noreturn]] void fail(const std::string& target, const char* step) {
  throw OutputError(target + ": " + step + " failed: " + std::strerror(errno));
}

}  // namespace

DurableFile::DurableFile(const std::filesystem::path& path, std::string target)
    : target_(std::move(target)) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(target_, "open");
  buffer_.reserve(kBufferBytes);
}

DurableFile::~DurableFile() {
  if (fd_ >= 0) ::close(fd_);
}

void DurableFile::write(const void* data, size_t size) {
  const char* bytes = static_cast<const char*>(data);
  if (buffer_.size() + size <= kBufferBytes) {
    buffer_.append(bytes, size);
    return;
  }
  flush();
  // Large blocks go straight to the kernel, without a copy into the buffer.
  while (size > 0) {
    const ssize_t written = ::write(fd_, bytes, size);
    if (written < 0 && errno == EINTR) continue;
    if (written == 0) errno = EIO;
    if (written <= 0) fail(target_, "write");
    bytes += written;
    size -= static_cast<size_t>(written);
  }
}

void DurableFile::flush() {
  size_t at = 0;
  while (at < buffer_.size()) {
    const ssize_t written = ::write(fd_, buffer_.data() + at, buffer_.size() - at);
    if (written < 0 && errno == EINTR) continue;
    if (written == 0) errno = EIO;
    if (written <= 0) fail(target_, "write");
    at += static_cast<size_t>(written);
  }
  buffer_.clear();
}

void DurableFile::commit() {
  flush();
  if (::fsync(fd_) != 0) fail(target_, "fsync");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(target_, "close");
}

void write_file_durably(const std::filesystem::path& path, const void* data, size_t size,
                        const std::string& target) {
  DurableFile file(path, target);
  file.write(data, size);
  file.commit();
}

}  // namespace wedge
