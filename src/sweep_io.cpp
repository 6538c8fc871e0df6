// Sweep files (yaml-cpp) and sweep CSVs.
#include <charconv>
#include <algorithm>
#include <cmath>
#include <functional>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "rnsim/io/output.hpp"
#include "rnsim/io/sweep.hpp"
#include "rnsim/io/urdf.hpp"
#include "controller_params.hpp"
#include "yaml_field.hpp"

namespace fs = std::filesystem;

namespace rnsim {

using namespace yamlio;

std::vector<std::string> SweepPlan::lawNames() const {
  std::vector<std::string> v;
  for (const SweepLaw& l : spec.laws) v.push_back(l.kind);
  return v;
}

namespace {

// Lengths along the end-effector chain from joint 1 (serial chains).
void chainGeometry(const Model& m, double& r_ex, double& reach) {
  const AccessibleArea a = accessibleArea(m);
  r_ex = a.radius;
  reach = a.attitude_link + a.free_reach;
}

std::string num(double v) {
  std::string s;
  appendNumber(s, v);
  return s;
}

}  // namespace

namespace {

// FNV-1a, 64 bits, as 16 hex digits: the sweep's fingerprint.
std::string fnv1a(const std::string& text, uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// Bounds of the counts in a sweep file (whole numbers, checked before any cast): starts,
// targets or grid points per set, and a seed (any 64-bit-safe value).
constexpr long kMaxSweepItems = 100000000L;
constexpr long kMaxSeed = 9007199254740992L;  // 2^53: every whole double below it is exact

// mode, integrator, time_limit, tolerance, sample_dt (defaults: SweepSpec's)
void parseSweepSettings(const Field& top, SweepSpec& spec) {
  if (top.has("mode"))
    spec.options.mode = top["mode"].choice({"kinematic", "dynamic"}) == "dynamic" ? SimMode::Dynamic : SimMode::Kinematic;
  if (top.has("integrator")) parseIntegrator(top["integrator"], spec.options.integrator);
  spec.time_limit = positiveOr(top, "time_limit", spec.time_limit);
  spec.tolerance = positiveOr(top, "tolerance", spec.tolerance);
  spec.options.output_dt = positiveOr(top, "sample_dt", spec.options.output_dt);
}

// laws: registered controllers with an end-effector goal in frame {A}, each once
std::vector<SweepLaw> parseSweepLaws(const Field& lf, const Model& m) {
  if (!lf.node().IsSequence() || lf.size() == 0) lf.fail("expected a non-empty list of laws, got " + lf.shown());
  std::vector<std::string> sweepable;
  for (const ControllerSpec& c : controllers())
    if (c.goal == GoalKind::EndEffector && c.goal_frame_A) sweepable.push_back(c.name);
  std::set<std::string> seen;
  std::vector<SweepLaw> laws;
  for (size_t i = 0; i < lf.size(); ++i) {
    const Field f = lf.at(i);
    f.requireMap();
    SweepLaw l;
    l.kind = f["controller"].choice(sweepable);
    if (!seen.insert(l.kind).second) f["controller"].fail("law '" + l.kind + "' listed twice");
    const ControllerSpec& cs = controller(l.kind);
    std::vector<std::string> allowed = {"controller"};
    for (const ParamSpec& ps : cs.params) allowed.push_back(ps.key);
    f.allowOnly(allowed);
    l.params = readControllerParams(f, cs, m);
    laws.push_back(l);
  }
  return laws;
}

// Plan units (deg, or m for prismatic joints) to SI.
Eigen::VectorXd toSI(const Eigen::VectorXd& plan_units, const Model& m) {
  Eigen::VectorXd v = plan_units;
  for (int k = 0; k < m.nj(); ++k) v(k) *= planUnitToSI(m, k);
  return v;
}

// starts.ranges_deg: [min, max] per joint (default [-180, 180]; metres for prismatic joints)
Eigen::MatrixXd startRanges(const Field& sf, int n) {
  Eigen::MatrixXd ranges(n, 2);
  for (int k = 0; k < n; ++k) ranges.row(k) << -180, 180;
  if (!sf.has("ranges_deg")) return ranges;
  const Field rf = sf["ranges_deg"];
  if (!rf.node().IsSequence() || static_cast<int>(rf.size()) != n) rf.fail("expected " + std::to_string(n) + " [min, max] pairs");
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd r = rf.at(k).vector(2);
    if (!(r(0) <= r(1))) rf.at(k).fail("min must be <= max");
    ranges.row(k) = r.transpose();
  }
  return ranges;
}

// starts.exclude: keep only starts whose |joint| (wrapped to [-180, 180]) is in [min, max] deg
std::function<bool(const Eigen::VectorXd&)> startFilter(const Field& sf, const Model& m) {
  if (!sf.has("exclude")) return [](const Eigen::VectorXd&) { return true; };
  const Field ef = sf["exclude"];
  ef.allowOnly({"joint", "min_abs_deg", "max_abs_deg"});
  const int joint = jointRef(ef["joint"], m);
  const double lo = nonNegativeOr(ef, "min_abs_deg", 0), hi = positiveOr(ef, "max_abs_deg", 180);
  if (!(lo < hi)) ef.fail("min_abs_deg must be < max_abs_deg");
  return [joint, lo, hi](const Eigen::VectorXd& th_deg) {
    const double a = std::abs(std::remainder(th_deg(joint), 360.0));
    return a >= lo && a <= hi;
  };
}

// starts.random {count, seed} within the ranges, or starts.grid {steps per joint}
std::vector<Eigen::VectorXd> parseStarts(const Field& sf, const Model& m) {
  sf.allowOnly({"random", "grid", "ranges_deg", "exclude"});
  const int n = m.nj();
  const Eigen::MatrixXd ranges = startRanges(sf, n);
  const auto keep = startFilter(sf, m);
  if (sf.has("random") == sf.has("grid")) sf.fail("give exactly one of 'random' or 'grid'");
  std::vector<Eigen::VectorXd> starts;
  if (sf.has("random")) {
    const Field rf = sf["random"];
    rf.allowOnly({"count", "seed"});
    const long count = rf["count"].wholeNumber(1, kMaxSweepItems);
    std::mt19937_64 rng(static_cast<uint64_t>(rf.has("seed") ? rf["seed"].wholeNumber(0, kMaxSeed) : 1));
    std::uniform_real_distribution<double> u(0, 1);
    for (long tries = 0; static_cast<long>(starts.size()) < count;) {
      Eigen::VectorXd th(n);
      for (int k = 0; k < n; ++k) th(k) = ranges(k, 0) + u(rng) * (ranges(k, 1) - ranges(k, 0));
      if (keep(th)) starts.push_back(toSI(th, m));
      if (++tries > 1000 * count) sf["exclude"].fail("the exclusion rejects (almost) every random start");  // count <= 1e8
    }
  } else {
    const Field gf = sf["grid"];
    gf.allowOnly({"steps"});
    const Field sf2 = gf["steps"];
    if (!sf2.node().IsSequence() || static_cast<int>(sf2.size()) != n)
      sf2.fail("expected " + std::to_string(n) + " whole numbers, got " + sf2.shown());
    std::vector<int> st(n), idx(n, 0);
    double total = 1;
    for (int k = 0; k < n; ++k) {
      st[k] = static_cast<int>(sf2.at(k).wholeNumber(1, kMaxSweepItems));
      total *= st[k];
    }
    if (total > kMaxSweepItems)
      sf2.fail("the grid has " + fmt(total) + " starts, more than " + std::to_string(kMaxSweepItems));
    for (int k = 0; k >= 0;) {
      Eigen::VectorXd th(n);
      for (int j = 0; j < n; ++j)
        th(j) = st[j] == 1 ? 0.5 * (ranges(j, 0) + ranges(j, 1))
                           : ranges(j, 0) + idx[j] * (ranges(j, 1) - ranges(j, 0)) / (st[j] - 1);
      if (keep(th)) starts.push_back(toSI(th, m));
      for (k = n - 1; k >= 0 && ++idx[k] == st[k]; --k) idx[k] = 0;
    }
  }
  if (starts.empty()) sf.fail("no start posture is left after the exclusion");
  return starts;
}

// Radius of a uniform random target in the region's disc or annulus (area-uniform) for
// the accessible radius R and the full reach F: inside [0, R), between [R, F),
// outside [F, kOutsideShell F), any [0, kOutsideShell F).
double regionRadius(const std::string& region, double R, double F, double v) {
  if (region == "inside") return R * std::sqrt(v);
  if (region == "between") return std::sqrt(R * R + v * (F * F - R * R));
  if (region == "outside") return std::sqrt(F * F + v * (kOutsideShellSquared * F * F - F * F));
  return kOutsideShell * F * std::sqrt(v);
}

// One target set in frame {A}: random {count, seed, region} or grid {x, y: [min, max, count]}
void parseTargetSet(const Field& tf, const SweepSpec& spec, std::vector<Eigen::Vector2d>& targets) {
  tf.allowOnly({"random", "grid"});
  if (tf.has("random") == tf.has("grid")) tf.fail("give exactly one of 'random' or 'grid'");
  if (tf.has("random")) {
    const Field rf = tf["random"];
    rf.allowOnly({"count", "seed", "region"});
    const long count = rf["count"].wholeNumber(1, kMaxSweepItems);
    const std::string region = rf.has("region") ? rf["region"].choice({"inside", "between", "outside", "any"}) : "inside";
    std::mt19937_64 rng(static_cast<uint64_t>(rf.has("seed") ? rf["seed"].wholeNumber(0, kMaxSeed) : 2));
    std::uniform_real_distribution<double> u(0, 1);
    const double R = std::max(spec.r_ex, 0.0);
    if (region == "inside" && !(R > 0)) rf["region"].fail("this robot has no accessible disc (R_ex <= 0)");
    for (long i = 0; i < count; ++i) {
      const double a = 2 * M_PI * u(rng), v = u(rng);
      const double r = regionRadius(region, R, spec.reach, v);
      targets.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    return;
  }
  const Field gf = tf["grid"];
  gf.allowOnly({"x", "y"});
  const Eigen::VectorXd gx = gf["x"].vector(3), gy = gf["y"].vector(3);
  const long nx = gf["x"].at(2).wholeNumber(1, kMaxSweepItems), ny = gf["y"].at(2).wholeNumber(1, kMaxSweepItems);
  if (gx(0) > gx(1) || gy(0) > gy(1)) gf.fail("x and y are [min, max, count] with min <= max");
  if (static_cast<double>(nx) * static_cast<double>(ny) > kMaxSweepItems)
    gf.fail("the grid has " + fmt(static_cast<double>(nx) * static_cast<double>(ny)) + " targets, more than " +
            std::to_string(kMaxSweepItems));
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      targets.emplace_back(nx == 1 ? gx(0) : gx(0) + i * (gx(1) - gx(0)) / (nx - 1),
                           ny == 1 ? gy(0) : gy(0) + j * (gy(1) - gy(0)) / (ny - 1));
}

// targets: one target set or a list of them
std::vector<Eigen::Vector2d> parseTargets(const Field& tf, const SweepSpec& spec) {
  std::vector<Eigen::Vector2d> targets;
  if (!tf.node().IsSequence()) {
    parseTargetSet(tf, spec, targets);
    return targets;
  }
  if (tf.size() == 0) tf.fail("expected at least one target set");
  for (size_t i = 0; i < tf.size(); ++i) parseTargetSet(tf.at(i), spec, targets);
  return targets;
}

}  // namespace

SweepPlan loadSweepString(const std::string& yaml, const std::string& path) {
  const YAML::Node root = parseYaml(yaml, path);
  const Field top(path, root, "", root.Mark());
  if (!root.IsMap()) top.fail("a sweep must be a mapping with keys model, laws, starts, targets, ...");
  top.allowOnly({"name", "model", "mode", "integrator", "time_limit", "tolerance", "sample_dt", "laws", "starts",
                 "targets"});
  SweepPlan sp;
  sp.path = path;
  sp.fingerprint = fnv1a(yaml);  // loadSweep adds the URDF's text
  SweepSpec& spec = sp.spec;
  spec.name = top.has("name") ? top["name"].text() : fs::path(path).stem().string();
  const Field mf = top["model"];
  spec.model = parseModel(mf, path, sp.urdf_path);
  try {
    chainGeometry(spec.model, spec.r_ex, spec.reach);
  } catch (const ModelError& e) {
    mf["urdf"].fail(e.what());
  }
  parseSweepSettings(top, spec);
  spec.laws = parseSweepLaws(top["laws"], spec.model);
  const std::vector<Eigen::VectorXd> starts = parseStarts(top["starts"], spec.model);
  const std::vector<Eigen::Vector2d> targets = parseTargets(top["targets"], spec);
  const double total = static_cast<double>(starts.size()) * static_cast<double>(targets.size()) * spec.laws.size();
  if (total > kMaxSweepItems)  // the case list is built in memory (until sweeps stream their cases)
    top["targets"].fail(fmt(total) + " cases (starts x targets x laws), more than " + std::to_string(kMaxSweepItems) +
                        ": split the sweep");
  long id = 0;  // case order: start, then target, then law
  for (const auto& s : starts)
    for (const auto& t : targets)
      for (int l = 0; l < static_cast<int>(spec.laws.size()); ++l) {
        SweepCase c;
        c.id = id++;
        c.theta0 = s;
        c.target_A = t;
        c.law = l;
        c.region = classifyTarget(spec, t);
        sp.cases.push_back(std::move(c));
      }
  return sp;
}

SweepPlan loadSweep(const std::string& path) {
  const std::string text = readTextFile(path, "sweep");
  SweepPlan sp = loadSweepString(text, path);
  std::string urdf;
  try {
    urdf = readTextFile(sp.urdf_path, "URDF");
  } catch (const PlanError&) {
  }
  sp.fingerprint = fnv1a(text + '\0' + urdf);
  return sp;
}

std::vector<size_t> shardIndices(size_t total, int k, int n) {
  std::vector<size_t> v;
  for (size_t i = static_cast<size_t>(k - 1); i < total; i += static_cast<size_t>(n)) v.push_back(i);
  return v;
}

std::string sweepCsvHeader(const SweepPlan& plan) {
  std::string h = "case,law";
  const Model& m = plan.spec.model;
  auto unit = [&](int k) { return m.bodies[m.dof_body[k]].joint == JointType::Prismatic ? "_m" : "_deg"; };
  for (int k = 0; k < m.nj(); ++k) h += ",start_" + m.jointName(k) + unit(k);
  h += ",target_A_x_m,target_A_y_m,region,outcome,final_error_m,time_to_tol_s,max_attitude_deg,min_sigma_m,steps,rhs_evals";
  for (int k = 0; k < m.nj(); ++k) h += ",final_" + m.jointName(k) + unit(k);
  h += ",r_ex_m,reach_m,sweep";
  return h;
}

std::string sweepCsvRow(const SweepPlan& plan, const SweepCase& c, const CaseResult& r) {
  const Model& m = plan.spec.model;
  std::string s = std::to_string(c.id) + "," + plan.spec.laws[static_cast<size_t>(c.law)].kind;
  for (int k = 0; k < c.theta0.size(); ++k) s += "," + num(c.theta0(k) / planUnitToSI(m, k));
  s += "," + num(c.target_A(0)) + "," + num(c.target_A(1)) + "," + regionName(c.region) + "," + outcomeName(r.outcome);
  s += "," + num(r.final_error) + "," + (r.time_to_tol < 0 ? std::string("") : num(r.time_to_tol)) + "," +
       num(r.max_attitude_deg) + "," + num(r.min_sigma) + "," + std::to_string(r.steps) + "," + std::to_string(r.rhs_evals);
  for (int k = 0; k < c.theta0.size(); ++k)
    s += "," + (r.theta_final.size() == c.theta0.size() ? num(r.theta_final(k) / planUnitToSI(m, k)) : std::string(""));
  s += "," + num(plan.spec.r_ex) + "," + num(plan.spec.reach);  // for tools/plot: the robot actually swept
  s += "," + plan.fingerprint;
  return s;
}

SweepRecord sweepRecord(const SweepPlan& plan, const SweepCase& c, const CaseResult& r) {
  // through the CSV text, so that a run and merged shards summarize identically
  SweepRecord rec;
  rec.id = c.id;
  rec.law = plan.spec.laws[static_cast<size_t>(c.law)].kind;
  rec.region = c.region;
  rec.outcome = r.outcome;
  rec.time_to_tol = r.time_to_tol < 0 ? -1 : std::stod(num(r.time_to_tol));
  rec.max_attitude_deg = std::stod(num(r.max_attitude_deg));
  return rec;
}

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> v;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') {
      v.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  v.push_back(cur);
  return v;
}

}  // namespace

namespace {
// A whole field as a double (std::from_chars: "3abc", "1e", " 2" are errors).
bool parseDouble(const std::string& f, double& v) {
  const char* end = f.data() + f.size();
  const auto r = std::from_chars(f.data(), end, v);
  return r.ec == std::errc() && r.ptr == end;
}
bool parseId(const std::string& f, long& v) {
  const char* end = f.data() + f.size();
  const auto r = std::from_chars(f.data(), end, v);
  return r.ec == std::errc() && r.ptr == end && v >= 0;
}
}  // namespace

SweepCsv readSweepCsv(const std::string& path) {
  const std::string text = readTextFile(path, "sweep CSV");
  if (!text.empty() && text.back() != '\n')
    throw PlanError(path + ":" + std::to_string(std::count(text.begin(), text.end(), '\n') + 1) +
                    ": the file ends in the middle of a row (cut short?)");
  std::istringstream in(text);
  SweepCsv out;
  auto getLine = [&](std::string& l) {
    if (!std::getline(in, l)) return false;
    if (!l.empty() && l.back() == '\r') l.pop_back();  // CRLF files
    return true;
  };
  if (!getLine(out.header) || out.header.rfind("case,law,", 0) != 0)
    throw PlanError(path + ":1: not an rnsim sweep CSV (header must start with 'case,law,')");
  const std::vector<std::string> h = splitCsv(out.header);
  auto col = [&](const std::string& name) {
    for (size_t i = 0; i < h.size(); ++i)
      if (h[i] == name) return i;
    throw PlanError(path + ":1: sweep CSV has no column '" + name + "' (from an older rnsim? run the sweep again)");
  };
  const size_t c_region = col("region"), c_outcome = col("outcome"), c_time = col("time_to_tol_s"),
               c_att = col("max_attitude_deg"), c_sweep = col("sweep");
  const std::vector<std::string> laws = controllerNames();
  std::string line;
  for (int lineno = 2; getLine(line); ++lineno) {
    if (line.empty()) continue;
    const std::vector<std::string> f = splitCsv(line);
    auto bad = [&](const std::string& what) { throw PlanError(path + ":" + std::to_string(lineno) + ": " + what); };
    if (f.size() != h.size()) bad("expected " + std::to_string(h.size()) + " fields, got " + std::to_string(f.size()));
    SweepRecord r;
    if (!parseId(f[0], r.id)) bad("case id '" + f[0] + "' is not a whole number >= 0");
    if (!f[c_time].empty() && !parseDouble(f[c_time], r.time_to_tol)) bad("malformed number '" + f[c_time] + "'");
    if (f[c_time].empty()) r.time_to_tol = -1;
    if (!parseDouble(f[c_att], r.max_attitude_deg)) bad("malformed number '" + f[c_att] + "'");
    for (size_t i = 2; i < f.size(); ++i) {  // every numeric column parses whole
      double v;
      if (i == c_region || i == c_outcome || i == c_sweep || f[i].empty()) continue;
      if (!parseDouble(f[i], v)) bad("column '" + h[i] + "': malformed number '" + f[i] + "'");
    }
    r.law = f[1];
    if (std::find(laws.begin(), laws.end(), r.law) == laws.end()) bad("unknown law '" + r.law + "'");
    const std::string& reg = f[c_region];
    r.region = reg == "inside" ? Region::Inside : reg == "between" ? Region::Between : Region::OutsideReach;
    if (reg != "inside" && reg != "between" && reg != "outside") bad("unknown region '" + reg + "'");
    const std::string& oc = f[c_outcome];
    r.outcome = oc == "reached" ? Outcome::Reached : oc == "stalled" ? Outcome::Stalled : oc == "timeout" ? Outcome::TimedOut : Outcome::Failed;
    if (oc != "reached" && oc != "stalled" && oc != "timeout" && oc != "failed") bad("unknown outcome '" + oc + "'");
    if (f[c_sweep].size() != 16 || f[c_sweep].find_first_not_of("0123456789abcdef") != std::string::npos)
      bad("column 'sweep': malformed fingerprint '" + f[c_sweep] + "'");
    if (out.fingerprint.empty()) out.fingerprint = f[c_sweep];
    if (f[c_sweep] != out.fingerprint) bad("row of another sweep (sweep " + f[c_sweep] + ", not " + out.fingerprint + ")");
    out.lines.push_back(line);
    out.records.push_back(r);
  }
  return out;
}

SweepCsv mergeSweepCsvs(const std::vector<std::string>& paths, long expect_total, const std::string& expect_fingerprint) {
  if (paths.empty()) throw PlanError("sweep-merge: no shard files given");
  SweepCsv all;
  std::map<long, size_t> where;
  std::vector<std::pair<long, size_t>> order;
  for (const std::string& p : paths) {
    SweepCsv s = readSweepCsv(p);
    if (all.header.empty()) all.header = s.header;
    if (s.header != all.header) throw PlanError(p + ":1: header differs from " + paths.front() + " (another sweep?)");
    if (!expect_fingerprint.empty() && !s.fingerprint.empty() && s.fingerprint != expect_fingerprint)
      throw PlanError(p + ":2: a shard of another sweep (sweep " + s.fingerprint + ", the sweep file gives " +
                      expect_fingerprint + ")");
    if (!all.fingerprint.empty() && !s.fingerprint.empty() && s.fingerprint != all.fingerprint)
      throw PlanError(p + ":2: a shard of another sweep than " + paths.front() + " (sweep " + s.fingerprint +
                      ", not " + all.fingerprint + ")");
    if (all.fingerprint.empty()) all.fingerprint = s.fingerprint;
    for (size_t i = 0; i < s.lines.size(); ++i) {
      const long id = s.records[i].id;
      if (where.count(id)) throw PlanError(p + ": case " + std::to_string(id) + " appears in more than one shard");
      where[id] = all.lines.size();
      all.lines.push_back(s.lines[i]);
      all.records.push_back(s.records[i]);
    }
  }
  std::vector<size_t> idx(all.lines.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return all.records[a].id < all.records[b].id; });
  SweepCsv sorted;
  sorted.header = all.header;
  sorted.fingerprint = all.fingerprint;
  for (size_t i : idx) {
    sorted.lines.push_back(all.lines[i]);
    sorted.records.push_back(all.records[i]);
  }
  if (expect_total > 0) {
    if (static_cast<long>(sorted.records.size()) != expect_total)
      throw PlanError("sweep-merge: " + std::to_string(sorted.records.size()) + " cases in the shards, the sweep has " +
                      std::to_string(expect_total) + " (a shard is missing?)");
  }
  for (size_t i = 0; i < sorted.records.size(); ++i)
    if (expect_total > 0 && sorted.records[i].id != static_cast<long>(i))
      throw PlanError("sweep-merge: case " + std::to_string(i) + " is missing");
  return sorted;
}

}  // namespace rnsim
