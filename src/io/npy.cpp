// NumPy .npy output of a trajectory (include/rnsim/io/npy.hpp).
#include "rnsim/io/npy.hpp"

#include <cstdint>
#include <algorithm>
#include <cstring>

namespace rnsim {

namespace {

// UTF-8 -> UTF-32; an invalid byte becomes U+FFFD.
std::u32string decodeUtf8(const std::string& s) {
  std::u32string out;
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    const int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1f) : len == 3 ? (c & 0x0f) : (c & 0x07);
    bool ok = len > 0 && i + static_cast<size_t>(len) <= s.size();
    for (int k = 1; ok && k < len; ++k) {
      const auto b = static_cast<unsigned char>(s[i + static_cast<size_t>(k)]);
      ok = (b >> 6) == 2;
      cp = (cp << 6) | (b & 0x3f);
    }
    out.push_back(ok ? cp : U'\uFFFD');
    i += ok ? static_cast<size_t>(len) : 1;
  }
  return out;
}

// A Python string literal of @p s ('...' with \\ and \' escaped; the names are ASCII).
std::string pyString(const std::string& s) {
  std::string o = "'";
  for (char c : s) {
    if (c == '\\' || c == '\'') o += '\\';
    o += c;
  }
  return o + "'";
}

void appendLittleEndian(std::string& out, const void* p, size_t n) {
  // x86-64 and aarch64 are little-endian; the static_assert keeps a big-endian build honest
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "rnsim's .npy writer assumes a little-endian host");
  out.append(static_cast<const char*>(p), n);
}

}  // namespace

bool isNpyPath(const std::string& path) { return path.size() > 4 && path.compare(path.size() - 4, 4, ".npy") == 0; }

std::string npyHeader(const std::vector<std::pair<std::string, std::string>>& fields, long rows) {
  std::string dict = "{'descr': [";
  for (size_t i = 0; i < fields.size(); ++i)
    dict += (i ? ", (" : "(") + pyString(fields[i].first) + ", " + pyString(fields[i].second) + ")";
  dict += "], 'fortran_order': False, 'shape': (" + std::to_string(rows) + ",), }";
  // magic (6) + version (2) + header length (2) + dict + padding + '\n' is a multiple of 64
  const size_t unpadded = 10 + dict.size() + 1;
  dict.append((64 - unpadded % 64) % 64, ' ');
  dict += '\n';
  if (dict.size() > 65535) throw OutputError("npy: the header of " + std::to_string(fields.size()) + " fields is too long");
  std::string h = "\x93NUMPY";
  h += '\x01';
  h += '\x00';
  h += static_cast<char>(dict.size() & 0xff);
  h += static_cast<char>(dict.size() >> 8);
  return h + dict;
}

NpyWriter::NpyWriter(AtomicFile& file, std::vector<std::string> names, std::vector<std::string> phase_names)
    : file_(file), names_(std::move(names)) {
  for (const std::string& p : phase_names) {
    phases_.push_back(decodeUtf8(p));
    phase_chars_ = std::max(phase_chars_, phases_.back().size());
  }
}

void NpyWriter::writeValues(const double* v) {
  values_.insert(values_.end(), v, v + names_.size());
  ++rows_;
}

void NpyWriter::finish() {
  std::vector<std::pair<std::string, std::string>> fields;
  for (size_t i = 0; i < names_.size(); ++i)
    fields.emplace_back(names_[i], i == 1 ? "<U" + std::to_string(phase_chars_) : "<f8");
  std::string out = npyHeader(fields, rows_);
  const size_t ncol = names_.size();
  out.reserve(out.size() + static_cast<size_t>(rows_) * ((ncol - 1) * 8 + phase_chars_ * 4));
  std::u32string name;
  for (long r = 0; r < rows_; ++r) {
    const double* v = values_.data() + static_cast<size_t>(r) * ncol;
    for (size_t i = 0; i < ncol; ++i) {
      if (i != 1) {
        appendLittleEndian(out, &v[i], 8);
        continue;
      }
      const auto k = static_cast<size_t>(v[1]);
      name = k < phases_.size() ? phases_[k] : std::u32string();
      name.resize(phase_chars_, U'\0');  // numpy pads `U` fields with NUL
      for (char32_t c : name) {
        const auto u = static_cast<std::uint32_t>(c);
        appendLittleEndian(out, &u, 4);
      }
    }
  }
  file_.write(out);
}

}  // namespace rnsim
