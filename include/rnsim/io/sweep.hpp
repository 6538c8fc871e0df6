/// @file
/// Sweep files (YAML, docs/sweeps.md) and sweep CSVs (one row per case), with shards.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "rnsim/sim/sweep.hpp"

namespace rnsim {

/// A parsed sweep: the spec and its full case list (in id order).
struct SweepPlan {
  std::string path;       ///< the sweep file
  std::string urdf_path;  ///< resolved URDF path
  /// 16 hex digits identifying the sweep (FNV-1a of the sweep file's text and the URDF's):
  /// every CSV row carries it, so shards of different sweeps are never merged.
  std::string fingerprint;
  SweepSpec spec;
  std::vector<SweepCase> cases;
  std::vector<std::string> lawNames() const;
};

/// Reads and validates a sweep file; errors as for plans (PlanError with file:line:col).
SweepPlan loadSweep(const std::string& path);
/// As loadSweep, from text.
SweepPlan loadSweepString(const std::string& yaml, const std::string& path);

/// Case indices of shard @p k of @p n (1-based k): ids with id % n == k - 1.
std::vector<size_t> shardIndices(size_t total, int k, int n);

/// Header line of a sweep CSV for @p plan (joint columns by name).
std::string sweepCsvHeader(const SweepPlan& plan);
/// One CSV row (no newline) for case @p c with result @p r.
std::string sweepCsvRow(const SweepPlan& plan, const SweepCase& c, const CaseResult& r);
/// The summary record of a computed case.
SweepRecord sweepRecord(const SweepPlan& plan, const SweepCase& c, const CaseResult& r);

/// A sweep CSV read back: header, rows (text) and their records, sorted by case id.
struct SweepCsv {
  std::string fingerprint;  ///< the sweep's (every row's `sweep` column)
  std::string header;
  std::vector<std::string> lines;
  std::vector<SweepRecord> records;
};
/// Reads a sweep CSV strictly (throws PlanError naming the file and line: a field count
/// other than the header's, a case id that is not a whole number >= 0, a law that is not
/// registered, a malformed number, rows of another sweep). CRLF line ends are accepted.
SweepCsv readSweepCsv(const std::string& path);
/// Merges shard CSVs: same header, disjoint ids; throws PlanError otherwise. Rows sorted
/// by id. With @p expect_total > 0, also checks that ids 0..expect_total-1 are all there.
SweepCsv mergeSweepCsvs(const std::vector<std::string>& paths, long expect_total = 0,
                        const std::string& expect_fingerprint = "");

}  // namespace rnsim
