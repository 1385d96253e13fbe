// Streaming output: one CSV row per output sample, flushed as it goes, so memory does
// not grow with duration and a run that stops early leaves a readable file.
#pragma once

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <limits>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/types.h"
#include "sim/sample.h"

namespace heavesim {

/// Appends numbers to a CSV line: 10 significant digits, locale-free, deterministic.
class CsvLine {
 public:
  CsvLine& operator<<(double v);
  CsvLine& operator<<(long v);
  const std::string& str() const { return line_; }
  void clear() { line_.clear(); }

 private:
  std::string line_;
};

/// A CSV file with a header row; rows are written and flushed every `flush_every`
/// rows into path.partial, which Close() renames to path (also after a failed run:
/// every row written is complete). A row the system did not take (disk full) makes
/// Close() throw WriteError (sim/output.h) and remove the partial file: a cut table is
/// never renamed into place.
class CsvWriter {
 public:
  CsvWriter(const std::string& path, const std::vector<std::string>& columns, int flush_every = 50);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  void Write(const CsvLine& line);
  void Flush();
  void Close();

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  int flush_every_;
  int pending_ = 0;
  int write_errno_ = 0;  // of the first write that failed
};

/// A CsvWriter of rows of numbers that formats and writes them on a thread of its own:
/// the rows are handed over in blocks of `flush_every`, each written and flushed there
/// as CsvWriter does, so a run does not wait for the numbers' formatting (std::to_chars,
/// 10 significant digits: 4 % of a closed-loop run). The bytes are those of CsvWriter
/// with CsvLine. At most kQueuedBlocks blocks wait, and written blocks come back to be
/// filled again, so a run allocates none after its first few (memory stays flat in
/// duration, also under a sanitizer's allocator, which holds freed memory back for a while).
/// Close() writes what is left and joins.
class BackgroundCsvWriter {
 public:
  BackgroundCsvWriter(const std::string& path, const std::vector<std::string>& columns, int flush_every = 50);
  ~BackgroundCsvWriter();
  BackgroundCsvWriter(const BackgroundCsvWriter&) = delete;
  BackgroundCsvWriter& operator=(const BackgroundCsvWriter&) = delete;
  void Write(const std::vector<double>& row);
  void Close();

 private:
  static constexpr std::size_t kQueuedBlocks = 4;
  struct Block {
    std::vector<double> values;
    std::vector<std::size_t> row_ends;  // one past each row's last value
  };
  void HandOver();  // filling_ to the thread (waiting while the queue is full), a spare back
  void Work();

  CsvWriter csv_;
  std::size_t rows_per_block_;
  Block filling_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Block> queue_;
  std::deque<Block> spare_;  // written blocks, emptied, with their capacity
  bool closing_ = false;
  bool closed_ = false;
  std::thread thread_;
};

/// roll about x, pitch about y, yaw about z (z-y-x order), radians.
Vec3 RollPitchYaw(const Quat& q);

/// The leading columns of timeseries.csv (the engine's), SI units in the names;
/// sim/run_columns.h appends the control columns and writes the rows.
const std::vector<std::string>& TimeseriesColumns();

/// Running mean / std / extremes (Welford): O(1) memory for any duration.
class RunningStats {
 public:
  void Add(double x);
  long count() const { return n_; }
  double mean() const { return mean_; }
  double stddev() const;  // population standard deviation
  double min() const { return min_; }
  double max() const { return max_; }
  double max_abs() const { return std::max(std::abs(min_), std::abs(max_)); }

 private:
  long n_ = 0;
  double mean_ = 0.0, m2_ = 0.0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = -std::numeric_limits<double>::infinity();
};

}  // namespace heavesim
