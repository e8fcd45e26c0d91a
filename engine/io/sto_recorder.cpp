// The .sto export: the OpenSim header, then tab-separated rows in shortest round-trip digits.
#include "engine/io/sto_recorder.h"

#include "engine/io/recorder.h"
#include "engine/schema/units.h"

namespace kjosim {

namespace {
constexpr std::size_t kBlockBytes = 256 * 1024;
}  // namespace

StoRecorder::StoRecorder(std::string path, long long rows, const std::string& name)
    : writer_(path), path_(std::move(path)), rows_(rows) {
  buffer_ = name + "\nversion=1\nnRows=" + std::to_string(rows) +
            "\nnColumns=4\ninDegrees=yes\nendheader\n"
            "time\tknee_angle_r\tknee_angle_r_desired\tmotor_current_A\n";
  buffer_.reserve(kBlockBytes + 256);
}

void StoRecorder::write(const Sample& row) {
  using recorder_detail::appendNumber;
  appendNumber(buffer_, row.t_s);
  buffer_.push_back('\t');
  appendNumber(buffer_, -row.theta_rad * kDegPerRad);  // OpenSim counts flexion negative
  buffer_.push_back('\t');
  appendNumber(buffer_, -row.theta_d_rad * kDegPerRad);
  buffer_.push_back('\t');
  appendNumber(buffer_, row.current_A);
  buffer_.push_back('\n');
  ++written_;
  if (buffer_.size() >= kBlockBytes) flush();
}

void StoRecorder::flush() {
  writer_.write(buffer_);
  buffer_.clear();
}

bool StoRecorder::commit() {
  flush();
  if (written_ != rows_) {  // the writer's destructor removes its temporary file
    error_ = path_ + ": the run wrote " + std::to_string(written_) + " rows, the header says " +
             std::to_string(rows_) + "; not written";
    return false;
  }
  return writer_.commit();
}

}  // namespace kjosim
