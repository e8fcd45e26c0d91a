#include "engine/io/recorder.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

#include "engine/io/file_ops.h"
#include "engine/io/io.h"

namespace kjosim {

namespace {
constexpr std::size_t kBlockBytes = 256 * 1024;
}  // namespace

void recorder_detail::appendNumber(std::string& out, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip, locale-free
  out.append(buf, res.ptr);
}

std::string csvHeader(std::size_t regressor_size) {
  return csvHeaderOf<kSignals>(regressor_size);
}

bool isRunCsvHeader(const std::string& line) {
  return isRunCsvHeaderOf<kSignals>(line);
}

void appendCsvRow(std::string& out, const Sample& r, std::size_t regressor_size) {
  appendCsvRowOf<kSignals>(out, r, regressor_size);
}

CsvRecorder::CsvRecorder(std::string path, std::size_t regressor_size)
    : path_(std::move(path)), regressor_size_(regressor_size) {
  std::string why;
  int fd = -1;
  switch (inspectWriteTarget(path_, &why)) {
    case WriteTarget::Refused:
      error_ = path_ + ": cannot be written: " + why;
      return;
    case WriteTarget::Stream:  // /dev/null, a terminal, a FIFO: rows go there directly
      direct_ = true;
      fd = file_ops::openStream(path_, &why);
      if (fd < 0) error_ = path_ + ": cannot be written: " + why;
      break;
    case WriteTarget::File:  // a planted link or file at the .partial name is not followed
      fd = file_ops::createExclusive(partialPath(), &why);
      if (fd < 0) error_ = partialPath() + ": cannot be written: " + why;
      break;
  }
  if (fd < 0) return;
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    error_ = writtenPath() + ": cannot be written: " + std::strerror(errno);
    ::close(fd);
    return;
  }
  buffer_.reserve(kBlockBytes + 4096);
  buffer_ = csvHeader(regressor_size_);
}

CsvRecorder::~CsvRecorder() {
  close();
}

void CsvRecorder::write(const Sample& row) {
  appendCsvRow(buffer_, row, regressor_size_);
  if (buffer_.size() >= kBlockBytes) flush();
}

void CsvRecorder::flush() {
  if (!file_ || buffer_.empty()) return;
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size() ||
      std::fflush(file_) != 0) {
    if (error_.empty()) error_ = writtenPath() + ": write failed: " + std::strerror(errno);
  }
  buffer_.clear();
}

bool CsvRecorder::close() {
  if (!file_) return error_.empty();
  flush();
  if (std::fclose(file_) != 0 && error_.empty()) {
    error_ = writtenPath() + ": close failed: " + std::strerror(errno);
  }
  file_ = nullptr;
  return error_.empty();
}

bool CsvRecorder::commit() {
  if (file_ && !direct_ && error_.empty()) {
    flush();
    if (error_.empty() && ::fsync(::fileno(file_)) != 0)
      error_ = partialPath() + ": sync failed: " + std::strerror(errno);
  }
  if (!close()) return false;
  if (direct_) return true;
  std::string why;
  if (!file_ops::renameOverRegular(partialPath(), path_, &why)) {
    error_ = path_ + ": " + why + " (the rows are in " + partialPath() + ")";
    return false;
  }
  return true;
}

std::string CsvRecorder::keepAs(const std::string& suffix) {
  close();
  if (direct_) return path_;
  const std::string target = path_ + suffix;
  std::string why;  // a link or node planted at target is left alone: the rows stay in .partial
  if (!file_ops::renameOverRegular(partialPath(), target, &why)) return partialPath();
  return target;
}

}  // namespace kjosim
