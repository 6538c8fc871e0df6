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

#include "rnsim/io/format.hpp"
#include "rnsim/io/output.hpp"
#include "rnsim/io/sweep.hpp"
#include "rnsim/io/urdf.hpp"
#include "rnsim/spatial/terms.hpp"
#include "io/controller_params.hpp"
#include "spatial/model_io.hpp"
#include "io/model_keys.hpp"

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
// Most cases in one sweep file (generated on the fly, so only time bounds it): 10^10 cases
// write about 2 TB of CSV.
constexpr double kMaxSweepCases = 1e10;

// mode, integrator, time_limit, tolerance, sample_dt (defaults: the spec's); planar or spatial
template <typename Spec>
void parseSweepSettings(const Field& top, Spec& spec) {
  if (top.has("mode"))
    spec.options.mode = top["mode"].choice({"kinematic", "dynamic"}) == "dynamic" ? SimMode::Dynamic : SimMode::Kinematic;
  if (top.has("integrator")) parseIntegrator(top["integrator"], spec.options.integrator);
  spec.time_limit = positiveOr(top, "time_limit", spec.time_limit);
  spec.tolerance = positiveOr(top, "tolerance", spec.tolerance);
  spec.options.output_dt = positiveOr(top, "sample_dt", spec.options.output_dt);
  spec.stall_stop_window = nonNegativeOr(top, "stall_stop_window", spec.stall_stop_window);
}

// laws: each {controller: one of @p names, its keys}, each controller once; @p parse(f,
// name) reads one
template <typename Law, typename Parse>
std::vector<Law> parseLawList(const Field& lf, const std::vector<std::string>& names, Parse parse) {
  if (!lf.node().IsSequence() || lf.size() == 0) lf.fail("expected a non-empty list of laws, got " + lf.shown());
  std::set<std::string> seen;
  std::vector<Law> laws;
  for (size_t i = 0; i < lf.size(); ++i) {
    const Field f = lf.at(i);
    f.requireMap();
    const std::string kind = f["controller"].choice(names);
    if (!seen.insert(kind).second) f["controller"].fail("law '" + kind + "' listed twice");
    laws.push_back(parse(f, kind));
  }
  return laws;
}

// laws: the registered controllers of @p m's backend whose goal may be a point of frame
// {A}, with their keys (not the goal: each case sets it). Each is built once here, to a
// zero target, so that its keys' errors name their file:line (`attitude_joints: auto` is
// chosen per case, at its start).
template <typename M>
std::vector<SweepLaw> parseSweepLaws(const Field& lf, const M& m, std::vector<std::string>& warnings) {
  constexpr Backend b = backendOf<M>();
  std::vector<std::string> sweepable;
  for (const ControllerSpec& c : controllers())
    if (c.supports(b) && c.goal == GoalKind::EndEffector && c.goal_frame_A) sweepable.push_back(c.name);
  return parseLawList<SweepLaw>(lf, sweepable, [&](const Field& f, const std::string& kind) {
    SweepLaw l;
    l.kind = kind;
    const ControllerSpec& cs = controller(l.kind);
    std::vector<std::string> allowed = cs.keys(b, true);
    allowed.insert(allowed.begin(), "controller");
    f.allowOnly(allowed);
    l.params = readControllerParams(f, cs, m);
    warnings.insert(warnings.end(), l.params.warnings.begin(), l.params.warnings.end());
    l.params.warnings.clear();
    ControllerParams probe = l.params;
    probe.automatic.clear();
    probe.target.frame = TaskFrame::A;
    probe.target.position = Eigen::VectorXd::Zero(taskDimOf<M>());
    buildController(f, cs, probe, m);
    return l;
  });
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
struct StartFilter {
  int joint = -1;  // -1: keep every start
  double lo = 0, hi = 180;
  bool keepValue(double deg) const {
    const double a = std::abs(std::remainder(deg, 360.0));
    return a >= lo && a <= hi;
  }
  bool keep(const Eigen::VectorXd& th_deg) const { return joint < 0 || keepValue(th_deg(joint)); }
};

template <typename M>
StartFilter startFilter(const Field& sf, const M& m) {
  StartFilter f;
  if (!sf.has("exclude")) return f;
  const Field ef = sf["exclude"];
  ef.allowOnly({"joint", "min_abs_deg", "max_abs_deg"});
  f.joint = jointRef(ef["joint"], m);
  f.lo = nonNegativeOr(ef, "min_abs_deg", 0);
  f.hi = positiveOr(ef, "max_abs_deg", 180);
  if (!(f.lo < f.hi)) ef.fail("min_abs_deg must be < max_abs_deg");
  return f;
}

// Plan units to SI per joint (deg -> rad, m -> m).
template <typename M>
Eigen::VectorXd unitScale(const M& m) {
  Eigen::VectorXd s(m.nj());
  for (int k = 0; k < m.nj(); ++k) s(k) = planUnitToSI(m, k);
  return s;
}

// starts.random {count, seed}: uniform in the ranges, filtered; a stream gives up (with
// the sweep file's location in the message) when one start takes kMaxStartDraws draws.
constexpr long kMaxStartDraws = 1000000;
template <typename M>
PointSet randomStarts(const Field& rf, const Eigen::MatrixXd& ranges, const StartFilter& keep, const M& m,
                      const std::string& fail_msg) {
  rf.allowOnly({"count", "seed"});
  PointSet set;
  set.count = rf["count"].wholeNumber(1, kMaxSweepItems);
  const uint64_t seed = static_cast<uint64_t>(rf.has("seed") ? rf["seed"].wholeNumber(0, kMaxSeed) : 1);
  const Eigen::VectorXd scale = unitScale(m);
  set.open = [=]() -> PointStream {
    auto rng = std::make_shared<std::mt19937_64>(seed);
    auto given = std::make_shared<long>(0);
    return [=](Eigen::VectorXd& th) {
      if (*given == set.count) return false;
      std::uniform_real_distribution<double> u(0, 1);
      th.resize(ranges.rows());
      for (long draws = 0;; ) {
        for (int k = 0; k < th.size(); ++k) th(k) = ranges(k, 0) + u(*rng) * (ranges(k, 1) - ranges(k, 0));
        if (keep.keep(th)) break;
        if (++draws == kMaxStartDraws) throw PlanError(fail_msg);
      }
      ++*given;
      th = th.cwiseProduct(scale);
      return true;
    };
  };
  Eigen::VectorXd probe;  // an exclusion that rejects every draw fails here, not mid-sweep
  set.open()(probe);
  return set;
}

// starts.grid {steps per joint}: every grid point in odometer order (last joint fastest), filtered.
template <typename M>
PointSet gridStarts(const Field& gf, const Eigen::MatrixXd& ranges, const StartFilter& keep, const M& m) {
  gf.allowOnly({"steps"});
  const Field sf2 = gf["steps"];
  const int n = m.nj();
  if (!sf2.node().IsSequence() || static_cast<int>(sf2.size()) != n)
    sf2.fail("expected " + std::to_string(n) + " whole numbers, got " + sf2.shown());
  std::vector<long> st(n);
  double total = 1;
  for (int k = 0; k < n; ++k) total *= static_cast<double>(st[k] = sf2.at(k).wholeNumber(1, kMaxSweepItems));
  if (total > kMaxSweepItems) sf2.fail("the grid has " + fmt(total) + " starts, more than " + std::to_string(kMaxSweepItems));
  auto value = [ranges, st](int j, long i) {
    return st[j] == 1 ? 0.5 * (ranges(j, 0) + ranges(j, 1)) : ranges(j, 0) + i * (ranges(j, 1) - ranges(j, 0)) / (st[j] - 1);
  };
  PointSet set;
  set.count = static_cast<long>(total);
  if (keep.joint >= 0) {  // the filter sees one joint: count its kept values
    long kept = 0;
    for (long i = 0; i < st[keep.joint]; ++i) kept += keep.keepValue(value(keep.joint, i));
    set.count = set.count / st[keep.joint] * kept;
  }
  const Eigen::VectorXd scale = unitScale(m);
  set.open = [=]() -> PointStream {
    auto idx = std::make_shared<std::vector<long>>(n, 0);
    auto done = std::make_shared<bool>(false);
    return [=](Eigen::VectorXd& th) {
      th.resize(n);
      while (!*done) {
        for (int j = 0; j < n; ++j) th(j) = value(j, (*idx)[j]);
        int k = n - 1;
        for (; k >= 0 && ++(*idx)[k] == st[k]; --k) (*idx)[k] = 0;
        *done = k < 0;
        if (keep.keep(th)) {
          th = th.cwiseProduct(scale);
          return true;
        }
      }
      return false;
    };
  };
  return set;
}

// starts.random {count, seed} within the ranges, or starts.grid {steps per joint}
template <typename M>
PointSet parseStarts(const Field& sf, const M& m) {
  sf.allowOnly({"random", "grid", "ranges_deg", "exclude"});
  const Eigen::MatrixXd ranges = startRanges(sf, m.nj());
  const StartFilter keep = startFilter(sf, m);
  if (sf.has("random") == sf.has("grid")) sf.fail("give exactly one of 'random' or 'grid'");
  const PointSet set = sf.has("random")
      ? randomStarts(sf["random"], ranges, keep, m,
                     sf.has("exclude") ? sf["exclude"].where() + ": the exclusion rejects (almost) every random start (none kept in " +
                                             std::to_string(kMaxStartDraws) + " draws)"
                                       : sf.where() + ": no random start found")
      : gridStarts(sf["grid"], ranges, keep, m);
  if (set.count == 0) sf.fail("no start posture is left after the exclusion");
  return set;
}

// Where targets are drawn: in the plane (dim 2) around joint 1 with the accessible radius
// R and the full reach F, or in space (dim 3) within the reach F.
struct TargetSpace {
  int dim = 2;
  double R = 0, F = 0;
};

// Radius of a uniform random target in the region for a planar sweep (area-uniform):
// inside [0, R), between [R, F), outside [F, kOutsideShell F), any [0, kOutsideShell F);
// a spatial one (volume-uniform): inside [0, F), outside [F, kOutsideShell F), any
// [0, kOutsideShell F).
double regionRadius(const std::string& region, const TargetSpace& sp, double v) {
  const double R = sp.R, F = sp.F;
  if (sp.dim == 3) {
    const double s3 = kOutsideShell * kOutsideShell * kOutsideShell;
    if (region == "inside") return F * std::cbrt(v);
    if (region == "outside") return F * std::cbrt(1 + v * (s3 - 1));
    return kOutsideShell * F * std::cbrt(v);
  }
  if (region == "inside") return R * std::sqrt(v);
  if (region == "between") return std::sqrt(R * R + v * (F * F - R * R));
  if (region == "outside") return std::sqrt(F * F + v * (kOutsideShellSquared * F * F - F * F));
  return kOutsideShell * F * std::sqrt(v);
}

// targets.random {count, seed, region}: uniform in the region around joint 1 (a direction
// uniform on the circle or the sphere, a radius by regionRadius)
PointSet randomTargets(const Field& rf, const TargetSpace& sp) {
  rf.allowOnly({"count", "seed", "region"});
  PointSet set;
  set.count = rf["count"].wholeNumber(1, kMaxSweepItems);
  const std::vector<std::string> regions = sp.dim == 3 ? std::vector<std::string>{"inside", "outside", "any"}
                                                       : std::vector<std::string>{"inside", "between", "outside", "any"};
  const std::string region = rf.has("region") ? rf["region"].choice(regions) : "inside";
  const uint64_t seed = static_cast<uint64_t>(rf.has("seed") ? rf["seed"].wholeNumber(0, kMaxSeed) : 2);
  if (sp.dim == 2 && region == "inside" && !(sp.R > 0)) rf["region"].fail("this robot has no accessible disc (R_ex <= 0)");
  set.open = [=]() -> PointStream {
    auto rng = std::make_shared<std::mt19937_64>(seed);
    auto i = std::make_shared<long>(0);
    return [=](Eigen::VectorXd& t) {
      if ((*i)++ == set.count) return false;
      std::uniform_real_distribution<double> u(0, 1);
      const double a = 2 * M_PI * u(*rng);
      if (sp.dim == 3) {
        const double z = 2 * u(*rng) - 1, r = regionRadius(region, sp, u(*rng)), c = std::sqrt(1 - z * z);
        t = r * Eigen::Vector3d(c * std::cos(a), c * std::sin(a), z);
        return true;
      }
      const double r = regionRadius(region, sp, u(*rng));
      t = Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
      return true;
    };
  };
  return set;
}

// targets.grid {x, y[, z]: [min, max, count]}: x outermost, the last axis innermost
PointSet gridTargets(const Field& gf, int dim) {
  const std::vector<std::string> axes = dim == 3 ? std::vector<std::string>{"x", "y", "z"} : std::vector<std::string>{"x", "y"};
  gf.allowOnly(axes);
  Eigen::MatrixXd g(dim, 2);
  std::vector<long> n(static_cast<size_t>(dim));
  double total = 1;
  for (int a = 0; a < dim; ++a) {
    if (!gf.has(axes[static_cast<size_t>(a)]))
      gf.fail("missing key '" + axes[static_cast<size_t>(a)] + "': a " + (dim == 3 ? "spatial" : "planar") +
              " robot's target grid is " + join(axes) + ", each [min, max, count]");
    const Field f = gf[axes[static_cast<size_t>(a)]];
    const Eigen::VectorXd v = f.vector(3);
    n[static_cast<size_t>(a)] = f.at(2).wholeNumber(1, kMaxSweepItems);
    if (v(0) > v(1)) f.fail("expected [min, max, count] with min <= max");
    g.row(a) << v(0), v(1);
    total *= static_cast<double>(n[static_cast<size_t>(a)]);
  }
  if (total > kMaxSweepItems) gf.fail("the grid has " + fmt(total) + " targets, more than " + std::to_string(kMaxSweepItems));
  PointSet set;
  set.count = static_cast<long>(total);
  set.open = [=]() -> PointStream {
    auto i = std::make_shared<long>(0);
    return [=](Eigen::VectorXd& t) {
      if (*i == set.count) return false;
      t.resize(dim);
      long rest = (*i)++;
      for (int a = dim - 1; a >= 0; --a) {  // the last axis counts fastest
        const long na = n[static_cast<size_t>(a)], ia = rest % na;
        rest /= na;
        t(a) = na == 1 ? g(a, 0) : g(a, 0) + ia * (g(a, 1) - g(a, 0)) / (na - 1);
      }
      return true;
    };
  };
  return set;
}

// The sets one after the other.
PointSet concatenate(const std::vector<PointSet>& sets) {
  PointSet all;
  for (const PointSet& s : sets) all.count += s.count;
  all.open = [sets]() -> PointStream {
    auto k = std::make_shared<size_t>(0);
    auto cur = std::make_shared<PointStream>(sets[0].open());
    return [=](Eigen::VectorXd& p) {
      while (!(*cur)(p)) {
        if (++*k == sets.size()) return false;
        *cur = sets[*k].open();
      }
      return true;
    };
  };
  return all;
}

// targets: one target set or a list of them
PointSet parseTargets(const Field& tf, const TargetSpace& sp) {
  auto one = [&](const Field& f) {
    f.allowOnly({"random", "grid"});
    if (f.has("random") == f.has("grid")) f.fail("give exactly one of 'random' or 'grid'");
    return f.has("random") ? randomTargets(f["random"], sp) : gridTargets(f["grid"], sp.dim);
  };
  if (!tf.node().IsSequence()) return one(tf);
  if (tf.size() == 0) tf.fail("expected at least one target set");
  std::vector<PointSet> sets;
  for (size_t i = 0; i < tf.size(); ++i) sets.push_back(one(tf.at(i)));
  return concatenate(sets);
}

// The joints' names and units, for the CSV.
template <typename M>
void jointColumns(const M& m, SweepPlan& sp) {
  for (int k = 0; k < m.nj(); ++k) {
    sp.joint_names.push_back(m.jointName(k));
    sp.prismatic.push_back(m.bodies[m.dof_body[k]].joint == JointType::Prismatic);
  }
}

// A spatial robot's sweep: the robot (wheels allowed: they stay still), the 3-D laws,
// starts as for planar robots, targets in space; `spec` keeps the common settings.
void loadSpatialSweep(const Field& top, SweepPlan& sp) {
  sp.backend = Backend::Spatial;
  auto s = std::make_shared<spatial::SweepSpec>();
  std::string wheels;
  s->name = sp.spec.name;
  s->model = spatial::parseSpatialModel(top["model"], sp.path, sp.urdf_path, wheels);
  try {
    s->reach = spatial::chainReach(s->model);
  } catch (const ModelError& e) {
    top["model"]["urdf"].fail(e.what());
  }
  parseSweepSettings(top, *s);
  s->laws = parseSweepLaws(top["laws"], s->model, sp.warnings);
  sp.starts = parseStarts(top["starts"], s->model);
  sp.targets = parseTargets(top["targets"], TargetSpace{3, 0, s->reach});
  jointColumns(s->model, sp);
  SweepSpec& c = sp.spec;  // what the CSV and the summary read
  c.time_limit = s->time_limit;
  c.tolerance = s->tolerance;
  c.reach = s->reach;
  c.options.mode = s->options.mode;
  c.options.integrator = s->options.integrator;
  c.options.output_dt = s->options.output_dt;
  c.laws = s->laws;
  c.stall_stop_window = s->stall_stop_window;
  sp.spatial = s;
}

}  // namespace

CaseRunner SweepPlan::runner() const {
  if (backend == Backend::Spatial) {
    const spatial::SweepSpec* s = spatial.get();
    return [s](const SweepCase& c) { return spatial::runCase(*s, c); };
  }
  const SweepSpec* s = &spec;
  return [s](const SweepCase& c) { return runCase(*s, c); };
}

SweepPlan loadSweepString(const std::string& yaml, const std::string& path) {
  const YAML::Node root = parseYaml(yaml, path);
  const Field top(path, root, "", root.Mark());
  if (!root.IsMap()) top.fail("a sweep must be a mapping with keys model, laws, starts, targets, ...");
  top.allowOnly({"name", "model", "mode", "integrator", "time_limit", "tolerance", "sample_dt", "stall_stop_window",
                 "laws", "starts", "targets"});
  SweepPlan sp;
  sp.path = path;
  sp.fingerprint = fnv1a(yaml);  // loadSweep adds the URDF's text
  SweepSpec& spec = sp.spec;
  spec.name = top.has("name") ? top["name"].text() : fs::path(path).stem().string();
  const Field mf = top["model"];
  if (mf.node().IsMap() && modelBackend(mf, path) == Backend::Spatial) {
    loadSpatialSweep(top, sp);
  } else {
    spec.model = parseModel(mf, path, sp.urdf_path);
    try {
      chainGeometry(spec.model, spec.r_ex, spec.reach);
    } catch (const ModelError& e) {
      mf["urdf"].fail(e.what());
    }
    parseSweepSettings(top, spec);
    spec.laws = parseSweepLaws(top["laws"], spec.model, sp.warnings);
    sp.starts = parseStarts(top["starts"], spec.model);
    sp.targets = parseTargets(top["targets"], TargetSpace{2, std::max(spec.r_ex, 0.0), spec.reach});
    jointColumns(spec.model, sp);
  }
  const double total = static_cast<double>(sp.starts.count) * static_cast<double>(sp.targets.count) * spec.laws.size();
  if (total > kMaxSweepCases)
    top["targets"].fail(fmt(total) + " cases (starts x targets x laws), more than " + fmt(kMaxSweepCases) +
                        ": split the sweep into several files");
  return sp;
}

SweepCaseStream::SweepCaseStream(const SweepPlan& plan, Shard shard)
    : plan_(plan), shard_(shard), starts_(plan.starts.open()) {}

bool SweepCaseStream::next(SweepCase& c) {
  const int laws = static_cast<int>(plan_.spec.laws.size());
  for (;;) {
    if (law_ == 0 && !(have_start_ && targets_(target_))) {  // targets done: the next start
      if (!starts_(start_)) return false;
      have_start_ = true;
      targets_ = plan_.targets.open();
      if (!targets_(target_)) return false;
    }
    const long id = id_++;
    const int law = law_;
    law_ = (law_ + 1) % laws;
    if (!shard_.holds(id)) continue;
    c.id = id;
    c.theta0 = start_;
    c.target_A = target_;
    c.law = law;
    c.region = plan_.backend == Backend::Spatial ? spatial::classifyTarget(*plan_.spatial, c.target_A)
                                                 : classifyTarget(plan_.spec, c.target_A);
    return true;
  }
}

std::vector<SweepCase> allCases(const SweepPlan& plan) {
  std::vector<SweepCase> v;
  SweepCaseStream s(plan);
  for (SweepCase c; s.next(c);) v.push_back(c);
  return v;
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

// Plan units per joint: degrees, or metres for prismatic joints.
namespace {
double unitToSI(const SweepPlan& p, size_t k) { return p.prismatic[k] ? 1.0 : kDeg; }
}  // namespace

bool isReferenceSetting(const SweepPlan& plan) {
  const IntegratorOptions& i = plan.spec.options.integrator;
  const IntegratorOptions ref = plan.backend == Backend::Spatial ? spatial::defaultSweepOptions().integrator
                                                                 : defaultSweepOptions().integrator;
  return i.method == ref.method && usesNewton(i) == usesNewton(ref) && i.rtol == ref.rtol && i.atol == ref.atol &&
         i.max_step == ref.max_step && i.max_num_steps == ref.max_num_steps && plan.spec.stall_stop_window == 0;
}

std::string sweepSettingsLine(const SweepPlan& plan) {
  const SimOptions& o = plan.spec.options;
  std::string s = "settings: " + std::string(simModeName(o.mode)) + ", " + integratorName(o.integrator) +
                  " rtol " + formatNumber(o.integrator.rtol) + " atol " + formatNumber(o.integrator.atol);
  if (o.integrator.max_step > 0) s += " max_step " + formatNumber(o.integrator.max_step) + " s";
  s += " max_num_steps " + std::to_string(o.integrator.max_num_steps);
  s += ", tolerance " + formatNumber(plan.spec.tolerance) + " m, time_limit " +
       formatNumber(plan.spec.time_limit) + " s, ";
  s += plan.spec.stall_stop_window > 0 ? "stall_stop_window " + formatNumber(plan.spec.stall_stop_window) + " s"
                                       : std::string("no early stop");
  s += isReferenceSetting(plan) ? ": the reference setting\n"
                                : ": not the reference setting, outcomes may differ from it (docs/sweeps.md)\n";
  return s;
}

std::string sweepCsvHeader(const SweepPlan& plan) {
  std::string h = "case,law";
  const size_t n = plan.joint_names.size();
  auto unit = [&](size_t k) { return plan.prismatic[k] ? "_m" : "_deg"; };
  for (size_t k = 0; k < n; ++k) h += "," + csvField("start_" + plan.joint_names[k] + unit(k));
  h += plan.targetDim() == 3 ? ",target_A_x_m,target_A_y_m,target_A_z_m" : ",target_A_x_m,target_A_y_m";
  h += ",region,outcome,final_error_m,time_to_tol_s,max_attitude_deg,min_sigma_m,steps,rhs_evals";
  for (size_t k = 0; k < n; ++k) h += "," + csvField("final_" + plan.joint_names[k] + unit(k));
  h += plan.backend == Backend::Spatial ? ",reach_m,sweep,shard" : ",r_ex_m,reach_m,sweep,shard";
  return h;
}

std::string sweepCsvRow(const SweepPlan& plan, const SweepCase& c, const CaseResult& r, Shard shard) {
  std::string s = std::to_string(c.id) + "," + plan.spec.laws[static_cast<size_t>(c.law)].kind;
  for (int k = 0; k < c.theta0.size(); ++k) s += "," + num(c.theta0(k) / unitToSI(plan, static_cast<size_t>(k)));
  for (int a = 0; a < c.target_A.size(); ++a) s += "," + num(c.target_A(a));
  s += std::string(",") + regionName(c.region) + "," + outcomeName(r.outcome);
  s += "," + num(r.final_error) + "," + (r.time_to_tol < 0 ? std::string("") : num(r.time_to_tol)) + "," +
       num(r.max_attitude_deg) + "," + num(r.min_sigma) + "," + std::to_string(r.steps) + "," + std::to_string(r.rhs_evals);
  for (int k = 0; k < c.theta0.size(); ++k)
    s += "," + (r.theta_final.size() == c.theta0.size() ? num(r.theta_final(k) / unitToSI(plan, static_cast<size_t>(k)))
                                                        : std::string(""));
  if (plan.backend == Backend::Planar) s += "," + num(plan.spec.r_ex);
  s += "," + num(plan.spec.reach);  // for tools/plot: the robot actually swept
  s += "," + plan.fingerprint + "," + shard.text();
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

// Fields of one CSV line, RFC 4180 quotes undone ("a,""b" -> a,"b).
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> v;
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      cur += '"';
      ++i;
    } else if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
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
bool parseLong(const std::string& f, long& v) {
  const char* end = f.data() + f.size();
  const auto r = std::from_chars(f.data(), end, v);
  return r.ec == std::errc() && r.ptr == end;
}
// "K/N" with 1 <= K <= N
bool parseShard(const std::string& f, Shard& s) {
  const size_t slash = f.find('/');
  long k = 0, n = 0;
  if (slash == std::string::npos || !parseLong(f.substr(0, slash), k) || !parseLong(f.substr(slash + 1), n)) return false;
  if (n < 1 || k < 1 || k > n || n > 1000000000L) return false;
  s.k = static_cast<int>(k);
  s.n = static_cast<int>(n);
  return true;
}
// Longest row a sweep CSV may have (real rows are a few hundred bytes).
constexpr std::streamsize kMaxCsvLine = 1 << 20;

std::unique_ptr<std::istream> openCsv(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw PlanError(path + ": is a directory, not a sweep CSV file");
  auto in = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*in) throw PlanError(path + ": cannot open sweep CSV file (does it exist?)");
  return in;
}
}  // namespace

SweepCsvReader::SweepCsvReader(const std::string& path) : owned_(openCsv(path)), in_(owned_.get()), name_(path) {
  readHeader();
}

SweepCsvReader::SweepCsvReader(std::istream& in, const std::string& name) : in_(&in), name_(name) { readHeader(); }

void SweepCsvReader::readHeader() {
  laws_ = controllerNames();
  lineno_ = 0;
  if (!getLine(header_) || header_.rfind("case,law,", 0) != 0) {
    lineno_ = 1;
    fail("not an rnsim sweep CSV (header must start with 'case,law,')");
  }
  columns_ = splitCsv(header_);
  auto col = [&](const std::string& c) {
    for (size_t i = 0; i < columns_.size(); ++i)
      if (columns_[i] == c) return i;
    fail("sweep CSV has no column '" + c + "' (from an older rnsim? run the sweep again)");
  };
  c_region_ = col("region");
  c_outcome_ = col("outcome");
  c_time_ = col("time_to_tol_s");
  c_att_ = col("max_attitude_deg");
  c_sweep_ = col("sweep");
  c_shard_ = col("shard");
}

SweepCsvReader::~SweepCsvReader() = default;

void SweepCsvReader::fail(const std::string& what) const {
  throw PlanError(name_ + ":" + std::to_string(lineno_) + ": " + what);
}

// One line without its end (LF or CRLF); false at the end of the input.
bool SweepCsvReader::getLine(std::string& l) {
  buf_.resize(static_cast<size_t>(kMaxCsvLine) + 1);  // once: the row buffer is the reader's
  in_->getline(buf_.data(), kMaxCsvLine + 1);
  const std::streamsize got = in_->gcount();
  ++lineno_;
  if (in_->bad()) fail("read error");
  if (got == 0 && in_->eof()) {
    l.clear();
    return false;
  }
  if (in_->fail() && !in_->eof()) fail("line longer than " + std::to_string(kMaxCsvLine) + " bytes");
  if (in_->eof()) fail("the file ends in the middle of a row (cut short?)");
  l.assign(buf_.data(), static_cast<size_t>(got - 1));  // gcount counts the '\n'
  if (!l.empty() && l.back() == '\r') l.pop_back();
  return true;
}

bool SweepCsvReader::next(std::string& line, SweepRecord& r) {
  do {
    if (!getLine(line)) return false;
  } while (line.empty());
  const std::vector<std::string> f = splitCsv(line);
  if (f.size() != columns_.size())
    fail("expected " + std::to_string(columns_.size()) + " fields, got " + std::to_string(f.size()));
  r = SweepRecord{};
  if (!parseLong(f[0], r.id) || r.id < 0) fail("case id '" + f[0] + "' is not a whole number >= 0");
  if (!f[c_time_].empty() && !parseDouble(f[c_time_], r.time_to_tol)) fail("malformed number '" + f[c_time_] + "'");
  if (f[c_time_].empty()) r.time_to_tol = -1;
  if (!parseDouble(f[c_att_], r.max_attitude_deg)) fail("malformed number '" + f[c_att_] + "'");
  for (size_t i = 2; i < f.size(); ++i) {  // every numeric column parses whole
    double v;
    if (i == c_region_ || i == c_outcome_ || i == c_sweep_ || i == c_shard_ || f[i].empty()) continue;
    if (!parseDouble(f[i], v)) fail("column '" + columns_[i] + "': malformed number '" + f[i] + "'");
  }
  r.law = f[1];
  if (std::find(laws_.begin(), laws_.end(), r.law) == laws_.end()) fail("unknown law '" + r.law + "'");
  const std::string& reg = f[c_region_];
  if (reg != "inside" && reg != "between" && reg != "outside") fail("unknown region '" + reg + "'");
  r.region = reg == "inside" ? Region::Inside : reg == "between" ? Region::Between : Region::OutsideReach;
  const std::string& oc = f[c_outcome_];
  if (oc != "reached" && oc != "stalled" && oc != "timeout" && oc != "failed") fail("unknown outcome '" + oc + "'");
  r.outcome = oc == "reached" ? Outcome::Reached : oc == "stalled" ? Outcome::Stalled : oc == "timeout" ? Outcome::TimedOut : Outcome::Failed;
  const std::string& fp = f[c_sweep_];
  if (fp.size() != 16 || fp.find_first_not_of("0123456789abcdef") != std::string::npos)
    fail("column 'sweep': malformed fingerprint '" + fp + "'");
  Shard sh;
  if (!parseShard(f[c_shard_], sh)) fail("column 'shard': expected K/N with 1 <= K <= N, got '" + f[c_shard_] + "'");
  if (fingerprint_.empty()) {
    fingerprint_ = fp;
    shard_ = sh;
  }
  if (fp != fingerprint_) fail("row of another sweep (sweep " + fp + ", not " + fingerprint_ + ")");
  if (sh.k != shard_.k || sh.n != shard_.n) fail("row of another shard (" + sh.text() + ", not " + shard_.text() + ")");
  if (!shard_.holds(r.id)) fail("case " + f[0] + " does not belong to shard " + shard_.text());
  if (r.id <= last_id_) fail("case " + f[0] + " after case " + std::to_string(last_id_) + " (ids must increase)");
  last_id_ = r.id;
  return true;
}

// One shard file being merged: its reader and the row it has read ahead.
struct SweepCsvMerge::Input {
  std::unique_ptr<SweepCsvReader> reader;
  std::string line;
  SweepRecord rec;
  bool has = false;
  void advance() { has = reader->next(line, rec); }
};

SweepCsvMerge::~SweepCsvMerge() = default;

// Opens every shard, reads its first row, and checks they are one complete set of shards
// of one sweep; keeps them indexed by shard K - 1.
SweepCsvMerge::SweepCsvMerge(const std::vector<std::string>& paths, long expect_total,
                             const std::string& expect_fingerprint)
    : expect_total_(expect_total) {
  if (paths.empty()) throw PlanError("sweep-merge: no shard files given");
  std::vector<Input> in(paths.size());
  int n = 0;
  const Input* first = nullptr;
  for (size_t i = 0; i < paths.size(); ++i) {
    in[i].reader = std::make_unique<SweepCsvReader>(paths[i]);
    const SweepCsvReader& r = *in[i].reader;
    if (i == 0) header_ = r.header();
    if (r.header() != header_) throw PlanError(paths[i] + ":1: header differs from " + paths[0] + " (another sweep?)");
    in[i].advance();
    if (!in[i].has) continue;  // an empty shard (more shards than cases) says nothing
    if (!expect_fingerprint.empty() && r.fingerprint() != expect_fingerprint)
      throw PlanError(paths[i] + ":2: a shard of another sweep (sweep " + r.fingerprint() + ", the sweep file gives " +
                      expect_fingerprint + ")");
    if (first && r.fingerprint() != first->reader->fingerprint())
      throw PlanError(paths[i] + ":2: a shard of another sweep than " + first->reader->name() + " (sweep " +
                      r.fingerprint() + ", not " + first->reader->fingerprint() + ")");
    if (first && r.shard().n != n)
      throw PlanError(paths[i] + ":2: shard " + r.shard().text() + " of a split into " + std::to_string(r.shard().n) +
                      ", " + first->reader->name() + " is of a split into " + std::to_string(n));
    if (!first) first = &in[i], n = r.shard().n;
  }
  if (first && static_cast<int>(paths.size()) != n)
    throw PlanError("sweep-merge: " + std::to_string(paths.size()) + " files for " + std::to_string(n) +
                    " shards (a shard is missing, or given twice?)");
  in_.resize(in.size());
  for (Input& m : in) {
    if (!m.has) continue;
    Input& slot = in_[static_cast<size_t>(m.reader->shard().k - 1)];
    if (slot.reader)
      throw PlanError(m.reader->name() + ":2: shard " + m.reader->shard().text() + " again (also " + slot.reader->name() + ")");
    slot = std::move(m);
  }
  for (Input& m : in)  // empty shards take the free places
    if (m.reader)
      for (Input& slot : in_)
        if (!slot.reader) {
          slot = std::move(m);
          break;
        }
}

bool SweepCsvMerge::next(std::string& line, SweepRecord& rec) {
  if (done_) return false;
  Input& m = in_[static_cast<size_t>(id_ % static_cast<long>(in_.size()))];  // case e is in shard e % N + 1
  if (m.has) {
    if (m.rec.id != id_)
      throw PlanError(m.reader->name() + ":" + std::to_string(m.reader->line()) + ": case " + std::to_string(id_) +
                      " is missing (this shard goes on with case " + std::to_string(m.rec.id) + ")");
    line = m.line.substr(0, m.line.rfind(',') + 1) + Shard{}.text();  // the shard column is the last
    rec = m.rec;
    m.advance();
    ++id_;
    return true;
  }
  done_ = true;
  for (const Input& o : in_)
    if (o.has)
      throw PlanError(o.reader->name() + ": case " + std::to_string(id_) + " is missing (a shard is missing or cut short?)");
  if (expect_total_ > 0 && id_ != expect_total_)
    throw PlanError("sweep-merge: " + std::to_string(id_) + " cases in the shards, the sweep has " +
                    std::to_string(expect_total_) + " (a shard is missing or cut short?)");
  return false;
}

}  // namespace rnsim
