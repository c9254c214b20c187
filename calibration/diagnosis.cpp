#include "calibration/diagnosis.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <stdexcept>

#include <Eigen/Dense>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include "sim/types.hpp"

namespace calibration {

std::map<std::string, double> curve_feature_values(const Curve& c, const CurveFeatureSettings& s) {
  return feature_values(curve_features(c.displacement, c.force, s));
}

namespace {

// A size (a force, a slope, an energy, a displacement at peak) scales with itself; the toe and
// the count of drops do not.
bool is_size(const std::string& feature) { return feature != "toe" && feature != "drops"; }

// An observation's standardised residual for a prediction (diagnosis.hpp, standardised_residual).
double residual_z(const Prediction& p, const Observation& o) {
  return standardised_residual(carried_prediction(p, o), o.measured, o.scale);
}

}  // namespace

double carried_prediction(const Prediction& p, const Observation& o) {
  double v = NAN;
  if (auto t = p.find(o.test); t != p.end())
    if (auto f = t->second.find(o.feature); f != t->second.end()) v = f->second;
  return std::isfinite(v) ? v * o.draw_factor + o.draw_offset : NAN;
}

Eigen::MatrixXd specimen_correlation(const std::vector<Observation>& obs, const std::vector<int>& idx, double keep,
                                     bool* correlated) {
  const int m = static_cast<int>(idx.size());
  Eigen::MatrixXd R = Eigen::MatrixXd::Identity(m, m);
  bool any = false;
  for (int a = 0; a < m; ++a) {
    const auto& ca = obs[idx[a]].correlation;
    for (int b = 0; b < m; ++b) {
      // only between two features scaled by the specimens (the default-cv ones have no sample)
      if (a == b || !obs[idx[a]].scale_from_sd || !obs[idx[b]].scale_from_sd) continue;
      if (const auto r = ca.find(obs[idx[b]].feature); r != ca.end()) {
        R(a, b) = keep * r->second;
        any = true;
      }
    }
  }
  if (correlated) *correlated = any;
  return 0.5 * (R + R.transpose());  // r(a, b) and r(b, a) come from the same pairs; exact symmetry
}

std::vector<Observation> observations_from_gap_map(const std::vector<GapRow>& rows, double default_cv) {
  std::vector<Observation> obs;
  for (const auto& g : rows) {
    if (g.feature == "scatter_cv" || g.feature == "diameter_exponent" || !std::isfinite(g.measured)) continue;
    Observation o;
    o.test = g.test;
    o.feature = g.feature;
    o.unit = g.unit;
    o.measured = g.measured;
    if (std::isfinite(g.measured_sd) && g.measured_sd > 0) {
      // The model predicts the specimens' mean, so a feature's noise is the mean's standard
      // error, sd / sqrt(n) (a published sd without its n: the sd itself, conservatively).
      o.scale = g.n >= 2 ? g.measured_sd / std::sqrt(static_cast<double>(g.n)) : g.measured_sd;
      if (g.feature == "drops" && g.n >= 2) o.scale = std::max(o.scale, 1.0 / std::sqrt(static_cast<double>(g.n)));
      o.scale_from_sd = true;
      o.n = g.n;
      o.correlation = g.correlation;
    } else {
      o.scale = default_cv * std::abs(g.measured);
      if (g.feature == "drops") o.scale = std::max(o.scale, 1.0);  // a count: at least one drop
    }
    if (g.feature == "toe" || g.feature == "displacement_at_peak") o.scale = std::max(o.scale, kDisplacementResolution_mm);
    o.measured_scale = o.scale;
    if (std::isfinite(g.simulated_sd) && g.simulated_sd > 0) {
      // The spread was measured about the base. A size (a force, a slope, an energy, a
      // displacement at peak) spreads in proportion to itself: a base whose peak is 16 times the
      // data's spreads 16 times as much in newtons, and near the data as much in per cent. So it
      // is carried to the measured value as a coefficient of variation, where the base's value
      // is resolved from zero (more than twice its spread); the toe and the count of drops are
      // not sizes and keep their spread as measured.
      double sd = g.simulated_sd;
      if (is_size(g.feature) && std::isfinite(g.simulated) && std::abs(g.simulated) > 2 * sd)
        sd *= std::abs(g.measured) / std::abs(g.simulated);
      o.simulator_sd = sd;
      o.scale = std::hypot(o.measured_scale, o.simulator_sd);
    }
    if (std::isfinite(g.base_draw) && std::isfinite(g.simulated)) {
      if (is_size(g.feature) && std::abs(g.base_draw) > 0)
        o.draw_factor = g.simulated / g.base_draw;
      else
        o.draw_offset = g.simulated - g.base_draw;
    }
    if (o.scale > 0) obs.push_back(o);
  }
  return obs;
}

TestMisfit::TestMisfit(const std::vector<Observation>& obs, const std::vector<int>& idx) : idx_(idx) {
  for (int i : idx) scale_.push_back(obs[i].scale);
  const Eigen::MatrixXd R = specimen_correlation(obs, idx, 1 - kCorrelationShrinkage, &correlated_);
  if (!correlated_) return;
  // Pairwise correlations over different subsets of specimens (columns for some, curves for
  // others) need not make a positive definite R: then the features count as independent.
  llt_.compute(R);
  correlated_ = llt_.info() == Eigen::Success;
}

Eigen::VectorXd TestMisfit::carried(const Prediction& p, const std::vector<Observation>& obs) const {
  Eigen::VectorXd v(static_cast<Eigen::Index>(idx_.size()));
  for (size_t a = 0; a < idx_.size(); ++a) v(static_cast<Eigen::Index>(a)) = carried_prediction(p, obs[idx_[a]]);
  return v;
}

double TestMisfit::operator()(const Eigen::VectorXd& carried, const Eigen::VectorXd& measured) const {
  Eigen::VectorXd z(carried.size());
  for (Eigen::Index a = 0; a < z.size(); ++a) z(a) = standardised_residual(carried(a), measured(a), scale_[a]);
  return correlated_ ? z.dot(llt_.solve(z)) : z.squaredNorm();
}

double misfit(const Prediction& p, const std::vector<Observation>& obs) {
  // The standardised residuals, grouped by test (features of one test share the specimens).
  std::map<std::string, std::vector<int>> by_test;
  for (size_t i = 0; i < obs.size(); ++i) by_test[obs[i].test].push_back(static_cast<int>(i));
  double J = 0;
  for (const auto& [test, idx] : by_test) {
    const TestMisfit block(obs, idx);
    Eigen::VectorXd measured(static_cast<Eigen::Index>(idx.size()));
    for (size_t a = 0; a < idx.size(); ++a) measured(static_cast<Eigen::Index>(a)) = obs[idx[a]].measured;
    J += block(block.carried(p, obs), measured);
  }
  return J;
}

namespace {

// One fitted coordinate: a parameter of an effect, for every test (shared) or for one test.
struct Slot {
  const EffectInfo* effect;
  int param;
  std::string test;  // "" = shared
  double lo, hi;     // bounds in the parameter's coordinate
  double none;       // the coordinate of "no effect" (material: the base's own value)
};

// A candidate model: the base plus one or two effects (at most one of them material).
struct Candidate {
  std::vector<const EffectInfo*> effects;
  std::vector<Slot> slots;
  std::string name() const {
    std::string s;
    for (auto* e : effects) s += (s.empty() ? "" : "+") + e->name;
    return s;
  }
};

// The moving least-squares plane through points (pts[j], value of `feature` in *pf[j]) at q:
// weights 1 / |pts[j] - q|^2 (a point at q is returned exactly); in ln(value) when `in_log`.
double mls_plane(const std::vector<std::vector<double>>& pts, const std::vector<const std::map<std::string, double>*>& pf,
                 const std::string& feature, const std::vector<double>& q, bool in_log) {
  const int n = static_cast<int>(pts.size()), np = static_cast<int>(q.size());
  auto g = [&](int j) { const double v = pf[j]->at(feature); return in_log ? std::log(v) : v; };
  std::vector<double> w(n);
  for (int j = 0; j < n; ++j) {
    double d2 = 0;
    for (int p = 0; p < np; ++p) d2 += (pts[j][p] - q[p]) * (pts[j][p] - q[p]);
    if (d2 < 1e-18) return in_log ? std::exp(g(j)) : g(j);
    w[j] = 1 / d2;
  }
  // Unknowns: the value at q and the gradient (as many of its components as the points allow).
  const int m = std::min(np + 1, n);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd phi(m);
    phi(0) = 1;
    for (int p = 1; p < m; ++p) phi(p) = pts[j][p - 1] - q[p - 1];
    A += w[j] * phi * phi.transpose();
    b += w[j] * g(j) * phi;
  }
  const Eigen::VectorXd c = A.completeOrthogonalDecomposition().solve(b);
  return in_log ? std::exp(c(0)) : c(0);
}

class Model {
 public:
  explicit Model(const DiagnosisInput& in) : in_(in) {
    for (const auto& o : in.observations) observed_tests_.insert(o.test);
  }

  Candidate candidate(const std::vector<const EffectInfo*>& effects) const {
    Candidate c;
    c.effects = effects;
    for (const EffectInfo* e : effects)
      for (int p = 0; p < static_cast<int>(e->parameters.size()); ++p) {
        const EffectParameter& ep = e->parameters[p];
        double none = to_coordinate(ep.coordinate, ep.none);
        if (e->kind == EffectKind::material) none = to_coordinate(ep.coordinate, in_.base_values.at(e->name).at(p));
        double lo = to_coordinate(ep.coordinate, ep.prior_lo), hi = to_coordinate(ep.coordinate, ep.prior_hi);
        if (lo > hi) std::swap(lo, hi);
        lo = std::min(lo, none);
        hi = std::max(hi, none);
        if (e->scope == EffectScope::per_test) {
          for (const auto& t : observed_tests_)
            if (in_.base.count(t)) c.slots.push_back({e, p, t, lo, hi, none});
        } else {
          c.slots.push_back({e, p, "", lo, hi, none});
        }
      }
    return c;
  }

  // Every feature of every simulated test at coordinates x (one per slot).
  Prediction predict(const Candidate& c, const std::vector<double>& x) const {
    Prediction out;
    const EffectInfo* material = nullptr;
    for (auto* e : c.effects)
      if (e->kind == EffectKind::material) material = e;
    for (const auto& [test, base_curve] : in_.base) {
      auto transformed = [&](const Curve& curve) {
        Curve cur = curve;
        for (const EffectInfo* e : c.effects) {
          if (e->kind != EffectKind::transform) continue;
          std::vector<double> v(e->parameters.size(), NAN);
          for (size_t s = 0; s < c.slots.size(); ++s) {
            const Slot& sl = c.slots[s];
            if (sl.effect == e && (sl.test.empty() || sl.test == test))
              v[sl.param] = from_coordinate(e->parameters[sl.param].coordinate, x[s]);
          }
          for (size_t p = 0; p < v.size(); ++p)
            if (!std::isfinite(v[p])) v[p] = e->parameters[p].none;  // a per-test slot of an unobserved test
          cur = apply_transform(*e, v, cur, in_.context.at(test));
        }
        return curve_feature_values(cur, in_.features);
      };
      const auto base_f = transformed(base_curve);
      if (!material) {
        out[test] = base_f;
        continue;
      }
      // The surrogate across the simulated points (the base and the levels, anywhere in the
      // box): a moving least-squares plane in ln(feature) (in the feature where a value is not
      // positive), weighted 1 / d^2 with d in prior spans, so that it passes through every
      // simulated point and, with one point per parameter besides the base, is the exact plane
      // through them.
      const auto& levels = in_.levels.at(material->name);
      const auto& bv = in_.base_values.at(material->name);
      const int np = static_cast<int>(bv.size());
      std::vector<std::vector<double>> pts;  // normalised coordinates
      std::vector<const std::map<std::string, double>*> pf;
      std::vector<std::map<std::string, double>> level_f;
      level_f.reserve(levels.size());
      for (const auto& lv : levels) level_f.push_back(transformed(lv.curves.at(test)));
      auto normalised = [&](const std::vector<double>& coords) {
        std::vector<double> q(np);
        for (int p = 0; p < np; ++p) {
          const auto& ep = material->parameters[p];
          const double lo = to_coordinate(ep.coordinate, ep.prior_lo), hi = to_coordinate(ep.coordinate, ep.prior_hi);
          q[p] = coords[p] / (std::abs(hi - lo) > 0 ? std::abs(hi - lo) : 1.0);
        }
        return q;
      };
      auto coords_of = [&](const std::vector<double>& values) {
        std::vector<double> u(np);
        for (int p = 0; p < np; ++p) u[p] = to_coordinate(material->parameters[p].coordinate, values[p]);
        return normalised(u);
      };
      pts.push_back(coords_of(bv));
      pf.push_back(&base_f);
      for (size_t l = 0; l < levels.size(); ++l) {
        pts.push_back(coords_of(levels[l].values));
        pf.push_back(&level_f[l]);
      }
      std::vector<double> uq(np, 0.0);
      for (size_t s = 0; s < c.slots.size(); ++s)
        if (c.slots[s].effect == material) uq[c.slots[s].param] = x[s];
      const std::vector<double> q = normalised(uq);
      std::map<std::string, double> result;
      for (const auto& [feature, fb] : base_f) {
        bool positive = true, finite = true;
        for (const auto* f : pf) {
          const double v = f->at(feature);
          positive = positive && v > 0;
          finite = finite && std::isfinite(v);
        }
        if (!finite) {
          result[feature] = NAN;
          continue;
        }
        result[feature] = mls_plane(pts, pf, feature, q, positive);
      }
      out[test] = result;
    }
    return out;
  }

  const DiagnosisInput& input() const { return in_; }

 private:
  const DiagnosisInput& in_;
  std::set<std::string> observed_tests_;
};

struct Objective {
  const Model* model;
  const Candidate* cand;
  const std::vector<Observation>* obs;
  std::vector<int> free;        // slot indices optimised; the rest held at `fixed`
  std::vector<double> fixed;
  std::vector<double> full(const double* t) const {
    std::vector<double> x = fixed;
    for (size_t q = 0; q < free.size(); ++q) {
      const Slot& s = cand->slots[free[q]];
      x[free[q]] = s.lo + t[q] * (s.hi - s.lo);  // t in [0, 1]
    }
    return x;
  }
};

double nlopt_objective(unsigned n, const double* t, double* grad, void* data) {
  (void)n;
  (void)grad;
  const auto* o = static_cast<const Objective*>(data);
  return misfit(o->model->predict(*o->cand, o->full(t)), *o->obs);
}

struct FitResult {
  std::vector<double> x;
  double J = 0;
};

// Minimises J over the free slots (all when `free` is empty) from several starts: "no effect",
// the box's centre and, for each slot, a quarter and three quarters of its range.
FitResult fit(const Model& m, const Candidate& c, const std::vector<Observation>& obs, std::vector<int> free = {},
              std::vector<double> fixed = {}, bool many_starts = true) {
  const int ns = static_cast<int>(c.slots.size());
  if (fixed.empty())
    for (const auto& s : c.slots) fixed.push_back(s.none);
  if (free.empty())
    for (int s = 0; s < ns; ++s) free.push_back(s);
  Objective o{&m, &c, &obs, free, fixed};
  const int k = static_cast<int>(free.size());
  auto norm = [&](int q, double x) {
    const Slot& s = c.slots[free[q]];
    return s.hi > s.lo ? (x - s.lo) / (s.hi - s.lo) : 0.0;
  };
  std::vector<std::vector<double>> starts;
  std::vector<double> t0(k), centre(k, 0.5);
  for (int q = 0; q < k; ++q) t0[q] = norm(q, fixed[free[q]]);
  starts.push_back(t0);
  if (many_starts) starts.push_back(centre);
  for (int q = 0; q < k && many_starts; ++q)
    for (double a : {0.25, 0.75}) {
      auto t = t0;
      t[q] = a;
      starts.push_back(t);
    }
  // A global search over what was simulated: from every simulated point of a material effect
  // (its levels and earlier checks), where the surrogate is exact. A fracture's features jump
  // between failure modes, and a local search from the box's few starts can settle in another
  // mode's basin while a simulated point sits next to the truth.
  for (const EffectInfo* e : c.effects) {
    if (!many_starts || e->kind != EffectKind::material) continue;
    for (const auto& lv : m.input().levels.at(e->name)) {
      auto t = t0;
      for (int q = 0; q < k; ++q) {
        const Slot& s = c.slots[free[q]];
        if (s.effect == e) t[q] = std::clamp(norm(q, to_coordinate(e->parameters[s.param].coordinate, lv.values[s.param])), 0.0, 1.0);
      }
      starts.push_back(t);
    }
  }
  FitResult best;
  best.x = fixed;
  best.J = misfit(m.predict(c, fixed), obs);
  std::vector<double> lo(k, 0.0), hi(k, 1.0);
  for (auto t : starts) {
    nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, static_cast<unsigned>(k));
    nlopt_set_lower_bounds(opt, lo.data());
    nlopt_set_upper_bounds(opt, hi.data());
    nlopt_set_min_objective(opt, nlopt_objective, &o);
    nlopt_set_xtol_abs1(opt, 1e-6);
    nlopt_set_ftol_abs(opt, 1e-9);
    nlopt_set_maxeval(opt, 400);
    std::vector<double> step(k, 0.1);
    nlopt_set_initial_step(opt, step.data());
    double J = 0;
    const nlopt_result rc = nlopt_optimize(opt, t.data(), &J);
    nlopt_destroy(opt);
    if (rc > 0 || rc == NLOPT_MAXEVAL_REACHED || rc == NLOPT_ROUNDOFF_LIMITED) {
      if (J < best.J) {
        best.J = J;
        best.x = o.full(t.data());
      }
    }
  }
  return best;
}

// Cross-validation folds over the observations: one each when there are at most 16, else 8.
std::vector<std::vector<int>> folds(int n) {
  const int K = n <= 16 ? n : 8;
  std::vector<std::vector<int>> f(K);
  for (int i = 0; i < n; ++i) f[i % K].push_back(i);
  return f;
}

double test_misfit(const Prediction& p, const std::vector<Observation>& obs, const std::string& test) {
  std::vector<Observation> sub;
  for (const auto& o : obs)
    if (o.test == test) sub.push_back(o);
  return misfit(p, sub);
}

// Fits a candidate on all observations (from `start` too, when given) and cross-validated.
EffectFit evaluate(const Model& m, const Candidate& c, double base_J, const Prediction& base_p, bool intervals,
                   const std::vector<double>& start = {}) {
  const auto& obs = m.input().observations;
  const int n = static_cast<int>(obs.size());
  EffectFit r;
  r.name = c.name();
  for (auto* e : c.effects) r.members.push_back(e->name);
  r.k = static_cast<int>(c.slots.size());
  FitResult best = start.empty() ? fit(m, c, obs) : fit(m, c, obs, {}, {}, false);
  if (!start.empty()) {
    const FitResult warm = fit(m, c, obs, {}, start, false);
    if (warm.J < best.J) best = warm;
  }
  r.coordinates = best.x;
  r.misfit_before = base_J;
  r.misfit_after = best.J;
  r.prediction = m.predict(c, best.x);
  std::set<std::string> tests;
  for (const auto& o : obs) tests.insert(o.test);
  for (const auto& t : tests) {
    r.test_before[t] = test_misfit(base_p, obs, t);
    r.test_after[t] = test_misfit(r.prediction, obs, t);
    r.test_heldout_after[t] = 0;
  }
  // Held out: each fold predicted by the fit to the others.
  r.heldout_before = base_J;
  for (const auto& fold : folds(n)) {
    std::vector<Observation> train, held;
    std::set<int> in_fold(fold.begin(), fold.end());
    for (int i = 0; i < n; ++i) (in_fold.count(i) ? held : train).push_back(obs[i]);
    // from "no effect" and from the fit to all (a local search from each: the folds differ
    // from the whole by one or a few features)
    FitResult f = fit(m, c, train, {}, {}, false);
    const FitResult warm = fit(m, c, train, {}, best.x, false);
    if (warm.J < f.J) f = warm;
    const Prediction p = m.predict(c, f.x);
    r.heldout_after += misfit(p, held);
    for (const auto& o : held) r.test_heldout_after[o.test] += misfit(p, {o});
  }
  r.evidence = (base_J - best.J) - r.k * std::log(std::max(n, 1));
  const int dof = n - r.k;
  const double limit = dof >= 1 ? boost::math::quantile(boost::math::chi_squared(dof), 0.95) : 0.0;
  // Explained: the misfit left is within the measured scatter, or at most a tenth of the base's
  // (the material effects' surrogates and the specimen noise leave a rest no effect removes).
  r.explains = r.evidence > 2 && ((dof >= 1 && best.J <= limit) || best.J <= 0.1 * base_J);
  r.verdict = r.explains              ? "explains the gap"
              : r.evidence > 2        ? "explains part of the gap"
              : best.J < base_J - 1e-9 ? "not worth its parameters"
                                       : "no effect on the measured features";
  // The parameters and their profile intervals (Delta J = max(1, J / dof): scaled when the
  // misfit left is larger than the noise).
  const double dJ = std::max(1.0, dof >= 1 ? best.J / dof : 1.0);
  for (size_t s = 0; s < c.slots.size(); ++s) {
    const Slot& sl = c.slots[s];
    const EffectParameter& ep = sl.effect->parameters[sl.param];
    ParameterEstimate pe;
    pe.effect = sl.effect->name;
    pe.name = ep.name;
    pe.test = sl.test;
    pe.unit = ep.unit;
    auto shown = [&](double u) { return from_coordinate(ep.coordinate, u) * ep.to_unit; };
    pe.value = shown(best.x[s]);
    pe.lo = pe.hi = NAN;
    if (intervals) {
      // The profile: J with this slot at u, the other slots refitted (shared, few) or held at
      // the best (per-test slots touch their own test only, so that is exact). Scanned over 25
      // points of the slot's range, then each end found by bisection between the outermost
      // point inside (J <= J_fit + dJ) and its neighbour outside: a sharp minimum (the synthetic
      // data's 32 features) lies between two grid points, and a grid alone would give it an
      // interval of zero width that misses the truth.
      std::vector<int> others;
      for (size_t q = 0; q < c.slots.size(); ++q)
        if (q != s && c.slots[q].test.empty() && c.slots.size() <= 3) others.push_back(static_cast<int>(q));
      auto profile = [&](double u) {
        std::vector<double> x = best.x;
        x[s] = u;
        double J = misfit(m.predict(c, x), obs);
        if (!others.empty()) J = std::min(J, fit(m, c, obs, others, x, false).J);
        return J;
      };
      const double limit_J = best.J + dJ;
      const int G = 25;
      double ulo = best.x[s], uhi = best.x[s];
      for (int g = 0; g <= G; ++g) {
        const double u = sl.lo + (sl.hi - sl.lo) * g / G;
        if (profile(u) <= limit_J) {
          ulo = std::min(ulo, u);
          uhi = std::max(uhi, u);
        }
      }
      // the grid point next outside each end (none: the end is the box's bound)
      const double step = (sl.hi - sl.lo) / G;
      auto refine = [&](double inside, double direction) {
        const double bound = direction < 0 ? sl.lo : sl.hi;
        if (!(std::abs(bound - inside) > 0)) return inside;
        double g = (inside - sl.lo) / step;
        g = direction < 0 ? std::ceil(g - 1e-9) - 1 : std::floor(g + 1e-9) + 1;
        double outside = std::clamp(sl.lo + g * step, sl.lo, sl.hi);
        if (profile(outside) <= limit_J) return outside;  // only the box's bound can be inside here
        for (int it = 0; it < 30 && std::abs(outside - inside) > 1e-6 * (sl.hi - sl.lo); ++it) {
          const double mid = 0.5 * (inside + outside);
          (profile(mid) <= limit_J ? inside : outside) = mid;
        }
        return inside;
      };
      ulo = refine(ulo, -1);
      uhi = refine(uhi, +1);
      pe.lo = shown(ulo);
      pe.hi = shown(uhi);
      if (pe.lo > pe.hi) std::swap(pe.lo, pe.hi);  // an inverse coordinate runs the other way
    }
    r.parameters.push_back(pe);
  }
  return r;
}

// The measurement that best tells two fitted models apart: the feature (of any simulated
// test) where their predictions differ most against the measured scale (or default_cv x value).
std::string separating_measurement(const EffectFit& a, const EffectFit& b, const DiagnosisInput& in) {
  double best = 0;
  std::string what;
  for (const auto& [test, fa] : a.prediction) {
    const auto tb = b.prediction.find(test);
    if (tb == b.prediction.end()) continue;
    for (const auto& [feature, va] : fa) {
      const double vb = tb->second.count(feature) ? tb->second.at(feature) : NAN;
      if (!std::isfinite(va) || !std::isfinite(vb) || feature == "drops") continue;
      double scale = in.default_cv * 0.5 * (std::abs(va) + std::abs(vb));
      for (const auto& o : in.observations)
        if (o.test == test && o.feature == feature) scale = o.scale;
      if (!(scale > 0)) continue;
      const double d = std::abs(va - vb) / scale;
      bool measured = false;
      for (const auto& o : in.observations) measured = measured || (o.test == test && o.feature == feature);
      if (!measured && d > best) {
        best = d;
        char buf[256];
        std::snprintf(buf, sizeof buf, "measuring %s's %s would separate them (%s predicts %.4g, %s %.4g)", test.c_str(),
                      feature.c_str(), a.name.c_str(), va, b.name.c_str(), vb);
        what = buf;
      }
    }
  }
  return what.empty() ? "no feature of these tests separates them" : what;
}

}  // namespace

double misfit_of_curves(const std::map<std::string, Curve>& curves, const DiagnosisInput& in) {
  Prediction p;
  for (const auto& [test, c] : curves) p[test] = curve_feature_values(c, in.features);
  return misfit(p, in.observations);
}

bool check_is_rough(const SimulatorCheck& c, double threshold) {
  return c.simulated_misfit > 2 * c.surrogate_misfit && c.simulated_misfit - c.surrogate_misfit > threshold;
}

Diagnosis diagnose(const DiagnosisInput& in) {
  if (in.observations.empty()) throw sim::UserError("the gap diagnosis: no measured feature to compare");
  for (const auto* e : in.effects)
    if (e->kind == EffectKind::material && (!in.levels.count(e->name) || !in.base_values.count(e->name)))
      throw sim::UserError("the gap diagnosis: effect '" + e->name + "' has no simulated levels");
  Model m(in);
  Diagnosis d;
  d.n = static_cast<int>(in.observations.size());
  d.base_prediction = m.predict(m.candidate({}), {});
  d.base_misfit = misfit(d.base_prediction, in.observations);
  d.threshold = boost::math::quantile(boost::math::chi_squared(d.n), 0.95);
  for (const auto* e : in.effects) d.ranked.push_back(evaluate(m, m.candidate({e}), d.base_misfit, d.base_prediction, true));
  std::stable_sort(d.ranked.begin(), d.ranked.end(), [](const EffectFit& a, const EffectFit& b) { return a.evidence > b.evidence; });
  // A gap: the base misfit beyond chi-square 95 %, or one effect strongly better than none
  // (evidence >= 6, "strong" on Kass and Raftery's scale of BIC differences) where a single
  // feature is far off (beyond Student's t of its specimens' n - 1 degrees of freedom, since its
  // scale holds their sample sd, at 95 % two-sided and Bonferroni-corrected for the n features):
  // such a feature can hide in a sum over many that agree. The evidence alone is not enough: the
  // simulator's crack path jumps between nearby parameters, so a material effect's check a few
  // per cent from the base is another draw of the path, and the best of several draws fits the
  // specimens' noise better than none by more than a smooth model's chi-square of k would (a
  // no-effect case of the full self-test: J 27.4 to 12.9 with a phloem 7 % softer, evidence 7.6;
  // its worst feature, the bending slope, 3.3 standard errors off by a sample sd half the
  // specimens' true one).
  double worst = 0;
  const double tail = 1 - 0.05 / (2.0 * d.n);
  for (const auto& o : in.observations) {
    const double z = residual_z(d.base_prediction, o);
    const double q = o.scale_from_sd && o.n >= 2 ? boost::math::quantile(boost::math::students_t(o.n - 1), tail)
                                                 : boost::math::quantile(boost::math::normal(), tail);
    if (z * z / (q * q) > worst) {
      worst = z * z / (q * q);
      d.max_z2 = z * z;
      d.single_threshold = q * q;
    }
  }
  // A transform of the curve (the measurement chain, the specimens' size, the rate) is a smooth
  // function of its k parameters with no crack path of its own, so the fall of J it gives where
  // nothing is missing is a chi-square of k degrees of freedom, and evidence >= 6 (a fall beyond
  // 6 + k ln n: p = 0.002 for k = 1 on 32 features, 5e-4 for the per-test compliance's k = 4) is
  // a gap by itself. A gap spread thinly over many features (a diameter 2.7 % off moves every
  // force of every test by 3 to 8 %) hides in J_base's chi-square of n and has no feature far off.
  for (const auto& r : d.ranked) {
    bool smooth = !r.members.empty();
    for (const auto& name : r.members) smooth = smooth && require_effect(name, "the gap diagnosis").kind == EffectKind::transform;
    if (smooth && r.evidence >= 6) {
      d.smooth_signal = r.name;
      break;
    }
  }
  if (d.base_misfit > d.threshold) d.route = GapRoute::chi_square;
  else if (!d.smooth_signal.empty()) d.route = GapRoute::smooth_effect;
  else if (!d.ranked.empty() && d.ranked.front().evidence >= 6 && worst > 1) d.route = GapRoute::far_off_feature;
  // Pairs among the best few (at most one material effect: two would need joint simulations).
  const int np = std::min<int>(in.pair_candidates, static_cast<int>(d.ranked.size()));
  for (int a = 0; a < np; ++a)
    for (int b = a + 1; b < np; ++b) {
      const EffectInfo& ea = require_effect(d.ranked[a].name, "the gap diagnosis");
      const EffectInfo& eb = require_effect(d.ranked[b].name, "the gap diagnosis");
      if (ea.kind == EffectKind::material && eb.kind == EffectKind::material) continue;
      if (!(d.ranked[a].evidence > 0 && d.ranked[b].evidence > 0)) continue;
      std::vector<double> start = d.ranked[a].coordinates;  // the two singles' fits side by side
      start.insert(start.end(), d.ranked[b].coordinates.begin(), d.ranked[b].coordinates.end());
      d.pairs.push_back(evaluate(m, m.candidate({&ea, &eb}), d.base_misfit, d.base_prediction, false, start));
    }
  std::stable_sort(d.pairs.begin(), d.pairs.end(), [](const EffectFit& a, const EffectFit& b) { return a.evidence > b.evidence; });
  // The answer.
  if (!d.significant()) {
    d.answer = "none";
  } else if (d.ranked.empty() || !d.ranked.front().explains) {
    d.answer = "unexplained";
  } else {
    const double top = d.ranked.front().evidence;
    for (const auto& r : d.ranked)
      if (r.explains && r.evidence >= top - 2) d.answer_members.push_back(r.name);
    for (const auto& n : d.answer_members) d.answer += (d.answer.empty() ? "" : "+") + n;
    if (d.answer_members.size() >= 2) d.separation = separating_measurement(d.ranked[0], d.ranked[1], in);
  }
  return d;
}

std::vector<TransformProfile> transform_profiles(const DiagnosisInput& in, int points) {
  if (points < 2) throw std::invalid_argument("transform_profiles: at least 2 points");
  Model m(in);
  std::vector<TransformProfile> out;
  for (const auto* e : in.effects) {
    if (e->kind != EffectKind::transform || e->parameters.size() != 1) continue;
    const Candidate c = m.candidate({e});
    if (c.slots.empty()) continue;
    TransformProfile tp;
    tp.effect = e->name;
    tp.fitted = static_cast<int>(c.slots.size());
    tp.per_test = e->scope == EffectScope::per_test;
    const Slot& s0 = c.slots.front();  // every slot of a one-parameter transform has its bounds
    std::vector<double> grid;
    for (int g = 0; g < points; ++g) grid.push_back(s0.lo + (s0.hi - s0.lo) * g / (points - 1));
    grid.push_back(s0.none);
    for (double v : grid) tp.points.push_back(m.predict(c, std::vector<double>(c.slots.size(), v)));
    out.push_back(std::move(tp));
  }
  return out;
}

std::map<std::string, Curve> fitted_curves(const DiagnosisInput& in, const EffectFit& fit, std::string& level) {
  level = "base";
  const std::map<std::string, Curve>* source = &in.base;
  for (const auto& name : fit.members) {
    const EffectInfo& e = require_effect(name, "the gap diagnosis");
    if (e.kind != EffectKind::material) continue;
    // the level nearest the fit, in the parameters' coordinates scaled by their prior ranges
    std::vector<double> v;
    for (const auto& p : fit.parameters)
      if (p.effect == name) v.push_back(p.value / e.parameters[v.size()].to_unit);
    double best = 0;
    const auto& bv = in.base_values.at(name);
    auto dist = [&](const std::vector<double>& w) {
      double d = 0;
      for (size_t k = 0; k < w.size(); ++k) {
        const auto& ep = e.parameters[k];
        const double span = std::abs(to_coordinate(ep.coordinate, ep.prior_hi) - to_coordinate(ep.coordinate, ep.prior_lo));
        const double q = (to_coordinate(ep.coordinate, w[k]) - to_coordinate(ep.coordinate, v[k])) / (span > 0 ? span : 1);
        d += q * q;
      }
      return d;
    };
    best = dist(bv);
    for (const auto& lv : in.levels.at(name))
      if (const double d = dist(lv.values); d < best) {
        best = d;
        source = &lv.curves;
        level.clear();
        for (size_t k = 0; k < lv.values.size(); ++k)
          level += (k ? ", " : "") + e.parameters[k].name + " = " + std::to_string(lv.values[k] * e.parameters[k].to_unit);
      }
  }
  std::map<std::string, Curve> out;
  for (const auto& [test, curve] : *source) {
    Curve c = curve;
    for (const auto& name : fit.members) {
      const EffectInfo& e = require_effect(name, "the gap diagnosis");
      if (e.kind != EffectKind::transform) continue;
      std::vector<double> v;
      for (size_t k = 0; k < e.parameters.size(); ++k) v.push_back(e.parameters[k].none);
      for (const auto& p : fit.parameters)
        if (p.effect == name && (p.test.empty() || p.test == test))
          for (size_t k = 0; k < e.parameters.size(); ++k)
            if (e.parameters[k].name == p.name) v[k] = p.value / e.parameters[k].to_unit;
      c = apply_transform(e, v, c, in.context.at(test));
    }
    out[test] = c;
  }
  return out;
}

}  // namespace calibration
