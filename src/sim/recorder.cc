#include "sim/recorder.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "sim/output.h"

namespace heavesim {

CsvLine& CsvLine::operator<<(double v) {
  if (!line_.empty()) line_ += ',';
  char buffer[40];
  // to_chars is locale-independent and exact for a given precision: same bytes every run
  auto res = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 10);
  line_.append(buffer, res.ptr);
  return *this;
}

CsvLine& CsvLine::operator<<(long v) {
  if (!line_.empty()) line_ += ',';
  line_ += std::to_string(v);
  return *this;
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns, int flush_every)
    : path_(path), flush_every_(flush_every) {
  file_ = std::fopen((path + ".partial").c_str(), "wb");
  if (!file_) throw std::runtime_error(path + ".partial: cannot open for writing");
  std::string header;
  for (const auto& c : columns) header += (header.empty() ? "" : ",") + c;
  header += '\n';
  if (std::fputs(header.c_str(), file_) == EOF && !write_errno_) write_errno_ = errno;
}

CsvWriter::~CsvWriter() {
  try {
    Close();
  } catch (const WriteError&) {
    // unwinding already: the partial file is gone, and the run's own error is the one to report
  }
}

void CsvWriter::Close() {
  if (!file_) return;
  if (std::fclose(file_) != 0 && !write_errno_) write_errno_ = errno;
  file_ = nullptr;
  const std::string partial = path_ + ".partial";
  if (!write_errno_ && std::rename(partial.c_str(), path_.c_str()) != 0) write_errno_ = errno;
  if (write_errno_) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw WriteError(path_, "cannot write the table", write_errno_);
  }
}

void CsvWriter::Write(const CsvLine& line) {
  if ((std::fputs(line.str().c_str(), file_) == EOF || std::fputc('\n', file_) == EOF) && !write_errno_)
    write_errno_ = errno;
  if (++pending_ >= flush_every_) Flush();
}

void CsvWriter::Flush() {
  if (std::fflush(file_) != 0 && !write_errno_) write_errno_ = errno;
  pending_ = 0;
}

BackgroundCsvWriter::BackgroundCsvWriter(const std::string& path, const std::vector<std::string>& columns,
                                         int flush_every)
    : csv_(path, columns, flush_every), rows_per_block_(static_cast<std::size_t>(std::max(flush_every, 1))) {
  thread_ = std::thread([this] { Work(); });
}

BackgroundCsvWriter::~BackgroundCsvWriter() {
  try {
    Close();
  } catch (const WriteError&) {
    // unwinding already (see ~CsvWriter)
  }
}

void BackgroundCsvWriter::Write(const std::vector<double>& row) {
  filling_.values.insert(filling_.values.end(), row.begin(), row.end());
  filling_.row_ends.push_back(filling_.values.size());
  if (filling_.row_ends.size() >= rows_per_block_) HandOver();
}

void BackgroundCsvWriter::HandOver() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < kQueuedBlocks; });
  queue_.push_back(std::move(filling_));
  filling_ = Block{};
  if (!spare_.empty()) {
    filling_ = std::move(spare_.front());
    spare_.pop_front();
  }
  changed_.notify_all();
}

void BackgroundCsvWriter::Work() {
  CsvLine line;
  for (;;) {
    Block block;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;  // closing, and everything written
      block = std::move(queue_.front());
      queue_.pop_front();
      changed_.notify_all();
    }
    std::size_t begin = 0;
    for (const std::size_t end : block.row_ends) {
      line.clear();
      for (std::size_t i = begin; i < end; ++i) line << block.values[i];
      csv_.Write(line);
      begin = end;
    }
    block.values.clear();
    block.row_ends.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    spare_.push_back(std::move(block));
  }
}

void BackgroundCsvWriter::Close() {
  if (closed_) return;
  closed_ = true;
  if (!filling_.row_ends.empty()) HandOver();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  thread_.join();
  csv_.Close();
}

const std::vector<std::string>& TimeseriesColumns() {
  static const std::vector<std::string> columns = {
      "time_s",
      "hull_x_m", "hull_y_m", "hull_z_m",
      "hull_roll_rad", "hull_pitch_rad", "hull_yaw_rad",
      "boom_tip_x_m", "boom_tip_y_m", "boom_tip_z_m",
      "load_x_m", "load_y_m", "load_z_m",
      "rope_length_m", "winch_length_m", "rope_tension_N",
      "alpha_rad", "beta_rad",
      "wave_elevation_m",
      "hull_heave_m", "boom_tip_heave_m", "load_heave_m", "swing_heave_m"};
  return columns;
}

Vec3 RollPitchYaw(const Quat& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return Vec3(roll, pitch, yaw);
}

void RunningStats::Add(double x) {
  ++n_;
  const double delta = x - mean_;
  mean_ += delta / double(n_);
  m2_ += delta * (x - mean_);
  min_ = std::min(min_, x);
  max_ = std::max(max_, x);
}

double RunningStats::stddev() const { return n_ > 0 ? std::sqrt(m2_ / double(n_)) : 0.0; }

}  // namespace heavesim
