/// @file
/// The trajectory as a NumPy `.npy` file (format version 1.0): one structured record per
/// sample, one field per trajectory column, named as the CSV's header names it (`t_s`,
/// `base_phi_deg`, ...). Numbers are little-endian float64 (`<f8`), with NaN where the
/// CSV has an empty field; `phase` is the phase's name (`<U` of the longest name). In
/// Python: `a = numpy.load("run.npy"); a["t_s"], a["phase"] == "III"`;
/// `pandas.DataFrame(a)` gives the CSV's table. The values are the CSV's before
/// formatting (all 17 digits, not 10).
#pragma once

#include <string>
#include <vector>

#include "rnsim/io/atomic_file.hpp"

namespace rnsim {

/// Collects rows and writes the `.npy` file on finish() (the header holds the row count,
/// so nothing is written before: a run that fails leaves no file, like the CSV's).
/// Memory: 8 bytes per value, e.g. 1.2 MB for the capture plan's 4,504 rows x 34 columns.
class NpyWriter {
 public:
  /// @p names: the columns (the second is the phase); @p phase_names: index -> name.
  NpyWriter(AtomicFile& file, std::vector<std::string> names, std::vector<std::string> phase_names);
  /// One row of values, as TrajectoryColumns::values gives them (v[1] the phase index).
  void writeValues(const double* v);
  /// Writes header and records to the file (then commit the AtomicFile).
  void finish();
  long rows() const { return rows_; }

 private:
  AtomicFile& file_;
  std::vector<std::string> names_;
  std::vector<std::u32string> phases_;  // UTF-32 (numpy's `U` fields)
  size_t phase_chars_ = 1;              // the `U` field's width
  std::vector<double> values_;          // rows x names
  long rows_ = 0;
};

/// The `.npy` header (magic, version 1.0, length, the dict, padding to 64 bytes) of
/// @p rows records of the given fields: descr as numpy writes it.
std::string npyHeader(const std::vector<std::pair<std::string, std::string>>& fields, long rows);

/// True if @p path names a NumPy file (ends in ".npy"): `rnsim run -o` then writes one.
bool isNpyPath(const std::string& path);

}  // namespace rnsim
