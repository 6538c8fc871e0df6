/// @file
/// Sweep files (YAML, docs/sweeps.md) and sweep CSVs (one row per case), with shards.
#pragma once

#include <cstdio>
#include <functional>
#include <istream>
#include <memory>
#include <string>
#include <vector>

#include "rnsim/io/spatial_plan.hpp"
#include "rnsim/sim/spatial_sweep.hpp"
#include "rnsim/sim/sweep.hpp"

namespace rnsim {

/// Points generated in order, one per call, from the start on every open(): random sets
/// replay their seed, grids count through their points. A sweep's starts and targets are
/// never held in memory, so a sweep of 10^7 cases parses in the time of its YAML.
using PointStream = std::function<bool(Eigen::VectorXd& point)>;  ///< false after the last point
struct PointSet {
  long count = 0;                      ///< points each stream yields
  std::function<PointStream()> open;   ///< a fresh stream from the first point
};

/// A parsed sweep: the spec and the generators of its cases (in id order: start, then
/// target, then law; case id = (start * targets + target) * laws + law).
struct SweepPlan {
  std::string path;       ///< the sweep file
  std::string urdf_path;  ///< resolved URDF path
  /// 16 hex digits identifying the sweep (FNV-1a of the sweep file's text and the URDF's):
  /// every CSV row carries it, so shards of different sweeps are never merged.
  std::string fingerprint;
  /// Planar: the robot, laws and settings. Spatial: the name, the laws, the settings, the
  /// tolerance and the reach; the robot is in `spatial`.
  SweepSpec spec;
  Backend backend = Backend::Planar;
  std::vector<std::string> warnings;  ///< for the user (a deprecated spelling read), as plans'; not in the outputs
  std::shared_ptr<const spatial::SweepSpec> spatial;  ///< spatial sweeps: robot, laws, settings
  std::vector<std::string> joint_names;  ///< the robot's joints in theta order
  std::vector<bool> prismatic;           ///< per joint: metres (else degrees) in the CSV
  PointSet starts;        ///< joint positions [rad, m]
  PointSet targets;       ///< targets in frame {A} [m] (2-vectors planar, 3-vectors spatial)
  long caseCount() const { return starts.count * targets.count * static_cast<long>(spec.laws.size()); }
  std::vector<std::string> lawNames() const;
  int targetDim() const { return backend == Backend::Spatial ? 3 : 2; }
  /// Runs one case of this sweep with its backend (thread-safe; the plan must outlive it).
  CaseRunner runner() const;
};

/// Reads and validates a sweep file; errors as for plans (PlanError with file:line:col).
SweepPlan loadSweep(const std::string& path);
/// As loadSweep, from text.
SweepPlan loadSweepString(const std::string& yaml, const std::string& path);

/// A shard of a sweep: K of N (1-based K) holds the cases with id % N == K - 1.
struct Shard {
  int k = 1, n = 1;
  bool holds(long id) const { return id % n == k - 1; }
  long caseCount(long total) const { return total / n + (total % n > k - 1 ? 1 : 0); }
  std::string text() const { return std::to_string(k) + "/" + std::to_string(n); }
};

/// The cases of one shard of @p plan, generated one at a time in id order (memory O(1)
/// in the number of cases). The plan must outlive the stream.
class SweepCaseStream {
 public:
  explicit SweepCaseStream(const SweepPlan& plan, Shard shard = {});
  /// The next case; false after the last. Throws PlanError if a generator fails (a start
  /// exclusion that rejects every random draw).
  bool next(SweepCase& c);

 private:
  const SweepPlan& plan_;
  Shard shard_;
  PointStream starts_, targets_;
  Eigen::VectorXd start_, target_;
  long id_ = 0;
  int law_ = 0;
  bool have_start_ = false;
};

/// Every case of @p plan (for small sweeps and tests: memory O(cases)).
std::vector<SweepCase> allCases(const SweepPlan& plan);

/// True when @p plan runs every case with the reference setting (docs/sweeps.md): the
/// backend's default sweep integrator (BDF, its own Newton iteration, rtol 1e-10, atol
/// 1e-12, no max_step; max_num_steps 500000 planar, 5000 spatial) and no early stop
/// (stall_stop_window 0). Outcomes under other settings may differ.
bool isReferenceSetting(const SweepPlan& plan);
/// The line that records @p plan's settings under its summary table: mode, integrator and
/// tolerances, success tolerance, time limit, early stop, and whether that is the reference
/// setting. sweep-merge --sweep writes the same, so a merged summary equals the run's.
std::string sweepSettingsLine(const SweepPlan& plan);

/// Header line of a sweep CSV for @p plan (joint columns by name).
std::string sweepCsvHeader(const SweepPlan& plan);
/// One CSV row (no newline) for case @p c of shard @p shard with result @p r.
std::string sweepCsvRow(const SweepPlan& plan, const SweepCase& c, const CaseResult& r, Shard shard = {});
/// The summary record of a computed case (through the CSV text, so that a run and merged
/// shards summarize identically).
SweepRecord sweepRecord(const SweepPlan& plan, const SweepCase& c, const CaseResult& r);

/// Reads a sweep CSV row by row, strictly: PlanError naming the file and line for a field
/// count other than the header's, a case id that is not a whole number >= 0 or not above
/// the previous row's, a law that is not registered, a malformed number, a row of another
/// sweep or shard, a line longer than 1 MiB, a file cut mid-row. CRLF line ends are accepted.
class SweepCsvReader {
 public:
  /// Opens @p path (PlanError if it cannot be read) and reads its header.
  explicit SweepCsvReader(const std::string& path);
  /// Reads from @p in, naming it @p name in errors.
  SweepCsvReader(std::istream& in, const std::string& name);
  ~SweepCsvReader();
  SweepCsvReader(const SweepCsvReader&) = delete;
  SweepCsvReader& operator=(const SweepCsvReader&) = delete;
  const std::string& header() const { return header_; }
  /// The next row and its record; false at the end of the file.
  bool next(std::string& line, SweepRecord& record);
  const std::string& fingerprint() const { return fingerprint_; }  ///< empty until a row is read
  Shard shard() const { return shard_; }                           ///< valid once a row is read
  const std::string& name() const { return name_; }
  long line() const { return lineno_; }                            ///< of the last row read

 private:
  std::unique_ptr<std::istream> owned_;
  std::istream* in_;
  std::string name_, header_, fingerprint_;
  std::vector<std::string> columns_;
  size_t c_region_ = 0, c_outcome_ = 0, c_time_ = 0, c_att_ = 0, c_sweep_ = 0, c_shard_ = 0;
  Shard shard_;
  long lineno_ = 0, last_id_ = -1;
  std::vector<std::string> laws_;
  std::vector<char> buf_;  // one row as read (kMaxCsvLine + 1 bytes, allocated once)
  void readHeader();
  bool getLine(std::string& l);
  [[noreturn]] void fail(const std::string& what) const;
};

/// Merges shard CSVs by streaming (memory O(shards)): one header, one sweep, shards
/// 1..N of the same N each once, every case once, ids in order. Rows come with their
/// shard column set to 1/1, so the merge is byte-identical to the unsharded run. With
/// @p expect_total > 0 (from the sweep file), also checks that no case is missing at the
/// end of a shard, and with @p expect_fingerprint that the shards are of that sweep.
/// Throws PlanError naming the file and line.
class SweepCsvMerge {
 public:
  explicit SweepCsvMerge(const std::vector<std::string>& paths, long expect_total = 0,
                         const std::string& expect_fingerprint = "");
  ~SweepCsvMerge();
  const std::string& header() const { return header_; }
  /// The next row in case order; false after the last (when the completeness checks pass).
  bool next(std::string& line, SweepRecord& record);

 private:
  struct Input;
  std::vector<Input> in_;
  std::string header_;
  long id_ = 0, expect_total_ = 0;
  bool done_ = false;
};

}  // namespace rnsim
