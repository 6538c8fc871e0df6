/// @file
/// The one number formatter for messages and reports: the shortest of "%.*g". (CSV
/// numbers use the exact %.10g writer of src/planar/output.cpp.)
#pragma once

#include <cstdio>
#include <string>

namespace rnsim {

/// @p v as printf("%.*g", precision, v): "0.5", "1e-12", "inf", "nan".
inline std::string formatNumber(double v, int precision = 10) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

}  // namespace rnsim
