#include "calibration/effects.hpp"

#include <cmath>
#include <limits>

#include "sim/types.hpp"

namespace calibration {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

EffectParameter param(std::string name, std::string unit, double to_unit, double lo, double hi, Coordinate c,
                      double none, std::vector<std::string> keys = {}) {
  EffectParameter p;
  p.name = std::move(name);
  p.unit = std::move(unit);
  p.to_unit = to_unit;
  p.prior_lo = lo;
  p.prior_hi = hi;
  p.coordinate = c;
  p.none = none;
  p.keys = std::move(keys);
  return p;
}

std::vector<LibraryEntry> make_library() {
  std::vector<LibraryEntry> lib;
  auto add = [&](EffectInfo e, bool available = true, std::string why = "") {
    lib.push_back({std::move(e), available, std::move(why)});
  };
  add({"anisotropy", "weaker and softer bonds across the grain than along it (the bond families of docs/stem.md)",
       "USDA Wood Handbook FPL-GTR-190, tables 5-1 and 5-3: bending strength over tension across the grain 19 to 37 "
       "(sigma_T / sigma_L about 0.027 to 0.053, widened to 0.025-0.1); E_L / E_T 12 to 67, and the lattice's "
       "E_T / E_L is about twice its bond ratio (0.0462 gives 0.1, `stemcut wood`), so k_T / k_L 0.008 to 0.1",
       EffectKind::material, EffectScope::shared,
       {param("strength_ratio", "-", 1, 0.025, 0.1, Coordinate::log, NAN, {"bond.across_grain.normal_strength_ratio"}),
        param("stiffness_ratio", "-", 1, 0.008, 0.1, Coordinate::log, NAN,
              {"bond.across_grain.normal_stiffness_ratio", "bond.across_grain.shear_stiffness_ratio"})}});
  add({"phloem", "a softer, weaker outer ring (the bark): factors on the xylem's bond stiffness and strength",
       "bark is far softer and weaker than the wood it covers (moduli of the order of 0.1-1 GPa against the wood's "
       "several GPa): an order of magnitude, 0.05 to 1, with no published value for Caragana",
       EffectKind::material, EffectScope::shared,
       {param("stiffness_factor", "-", 1, 0.05, 1, Coordinate::log, NAN,
              {"tissue.phloem.normal_stiffness_factor", "tissue.phloem.shear_stiffness_factor"}),
        param("strength_factor", "-", 1, 0.05, 1, Coordinate::log, NAN,
              {"tissue.phloem.normal_strength_factor", "tissue.phloem.shear_strength_factor"})}});
  add({"strength_scatter", "Weibull scatter of every bond's strengths (shape m, the mean kept), in every tissue",
       "Weibull moduli of clear wood's strength of about 3 to 20 (the size effect of timber design codes rests on "
       "m of about 5); inf = no scatter",
       EffectKind::material, EffectScope::shared,
       {param("weibull_shape", "-", 1, 3, 20, Coordinate::inverse, NAN,
              {"tissue.xylem.weibull_shape", "tissue.phloem.weibull_shape", "tissue.pith.weibull_shape"})}});
  add({"softening", "post-peak toughness: every bond softens linearly from its strength to zero over lambda x its "
       "break opening instead of snapping (sim/bonds.hpp), its fracture energy x lambda",
       "wood's mode I fracture toughness for a split along the grain (TL, RL), 0.2 to 0.5 MPa m^0.5 (USDA Wood "
       "Handbook FPL-GTR-190, ch. 5, fracture toughness), is G = K^2 / E' of about 100 to 400 J/m^2 against the "
       "across-grain bond's snap energy sigma_T^2 / (2 k_T) = 123 J/m^2 (the wood set): lambda 1 to 3, widened to 4; "
       "the fibre bonds, whose cross-grain fracture energy is higher, would take more",
       EffectKind::material, EffectScope::shared,
       {param("opening_ratio", "-", 1, 1, 4, Coordinate::linear, NAN, {"bond.softening_ratio"})}});
  add({"diameter", "specimens thicker or thinner than nominal: the model scaled whole, F x s^n, displacement x s",
       "table7's diameters lie within -7 % and +6 % of their means (5.53 to 6.36 mm): s from 0.9 to 1.1",
       EffectKind::transform, EffectScope::shared, {param("scale", "-", 1, 0.9, 1.1, Coordinate::linear, 1)}});
  add({"fixture_compliance", "a spring in series with the specimen (frame, grips, supports): x + C F",
       "a tabletop tester's frame is 10 to 100 kN/mm (C 0.01 to 0.1 mm/kN); wedge grips on a thin stem and "
       "supports on bark add up to several mm/kN: 0 to 10 mm/kN, an order of magnitude, one per fixture",
       EffectKind::transform, EffectScope::per_test,
       {param("compliance", "mm/kN", 1e6, 0, 1e-5, Coordinate::linear, 0)}});
  add({"seating_toe", "the loading noses' seating and the bark's crushing: x + delta0 F / (F + 0.05 F_peak)",
       "of the order of the bark's thickness on a 6 mm stem (docs/stem.md: the outer ring, about 0.5 mm): 0 to 0.5 mm",
       EffectKind::transform, EffectScope::per_test,
       {param("toe", "mm", 1e3, 0, 0.5e-3, Coordinate::linear, 0)}});
  add({"sensor_lowpass", "the load cell and amplifier's first-order lag, tau dF_m/dt + F_m = F, t = x / v_rig",
       "a universal tester's force channel: from a 1 kHz conditioner (tau 0.16 ms) to a heavily filtered channel "
       "(1 s), an order of magnitude: 0 to 1 s",
       EffectKind::transform, EffectScope::shared, {param("tau", "s", 1, 0, 1, Coordinate::linear, 0)}});
  add({"rate", "loading-rate dependence of wood: F x (1 + beta log10(v_rig / v_ref))",
       "USDA Wood Handbook FPL-GTR-190, ch. 5 (rate of loading): strength rises by several to about 10 % per "
       "tenfold rate: beta 0 to 0.1 per decade",
       EffectKind::transform, EffectScope::shared, {param("beta", "1/decade", 1, 0, 0.1, Coordinate::linear, 0)}});
  return lib;
}

}  // namespace

const std::vector<LibraryEntry>& effect_library() {
  static const std::vector<LibraryEntry> lib = make_library();
  return lib;
}

const EffectInfo& require_effect(const std::string& name, const std::string& where) {
  std::string known;
  for (const auto& e : effect_library()) {
    if (e.info.name == name) {
      if (!e.available) throw sim::UserError(where + ": effect '" + name + "' is " + e.why_not);
      return e.info;
    }
    if (e.available) known += (known.empty() ? "" : ", ") + e.info.name;
  }
  throw sim::UserError(where + ": unknown effect '" + name + "' (the library: " + known + ")");
}

double to_coordinate(Coordinate c, double v) {
  switch (c) {
    case Coordinate::log: return std::log(v);
    case Coordinate::inverse: return std::isinf(v) ? 0.0 : 1.0 / v;
    default: return v;
  }
}

double from_coordinate(Coordinate c, double u) {
  switch (c) {
    case Coordinate::log: return std::exp(u);
    case Coordinate::inverse: return u <= 0 ? kInf : 1.0 / u;
    default: return u;
  }
}

Curve apply_transform(const EffectInfo& e, const std::vector<double>& v, const Curve& c, const TestContext& t) {
  if (e.kind != EffectKind::transform) throw sim::UserError("effect '" + e.name + "' is not a transform of the curve");
  Curve out = c;
  const size_t n = c.force.size();
  double peak = 0;
  for (double f : c.force) peak = std::max(peak, f);
  if (e.name == "diameter") {
    // Exact similarity: every length x s, every stress the same, so forces x s^n.
    const double s = v.at(0), fs = std::pow(s, t.size_exponent);
    for (size_t k = 0; k < n; ++k) {
      out.displacement[k] *= s;
      out.force[k] *= fs;
    }
  } else if (e.name == "fixture_compliance") {
    for (size_t k = 0; k < n; ++k) out.displacement[k] += v.at(0) * std::max(0.0, c.force[k]);
    // Where the force falls faster than the spring can give back, the specimen would have to
    // go back: under a crosshead that keeps moving it snaps instead (a vertical drop).
    for (size_t k = 1; k < n; ++k) out.displacement[k] = std::max(out.displacement[k], out.displacement[k - 1]);
  } else if (e.name == "seating_toe") {
    // A saturating series spring: it takes delta0 / 2 at 5 % of the peak and ~delta0 at the peak.
    const double fs = 0.05 * peak;
    for (size_t k = 0; k < n; ++k) {
      const double f = std::max(0.0, c.force[k]);
      if (fs > 0) out.displacement[k] += v.at(0) * f / (f + fs);
    }
    // The added displacement is increasing in F, so where F falls the curve would go back:
    // the seating does not spring back (a crushed bark stays crushed), hold its largest value.
    double held = 0;
    for (size_t k = 0; k < n; ++k) {
      const double add = out.displacement[k] - c.displacement[k];
      held = std::max(held, add);
      out.displacement[k] = c.displacement[k] + held;
    }
  } else if (e.name == "sensor_lowpass") {
    const double tau = v.at(0);
    if (tau > 0 && t.rig_speed > 0 && t.tester_load_cell) {
      // Exact for a force linear in time over each step (first-order lag; t = x / v_rig).
      double y = c.force[0];
      for (size_t k = 1; k < n; ++k) {
        const double dt = (c.displacement[k] - c.displacement[k - 1]) / t.rig_speed;
        const double a = dt > 0 ? std::exp(-dt / tau) : 1.0;
        const double slope = dt > 0 ? (c.force[k] - c.force[k - 1]) / dt : 0.0;
        // y' = (F - y) / tau with F = F_{k-1} + slope s: the solution over dt
        y = c.force[k] - slope * tau + (y - c.force[k - 1] + slope * tau) * a;
        out.force[k] = y;
      }
    }
  } else if (e.name == "rate") {
    if (t.rig_speed > 0 && t.reference_speed > 0) {
      const double f = std::max(0.0, 1 + v.at(0) * std::log10(t.rig_speed / t.reference_speed));
      for (size_t k = 0; k < n; ++k) out.force[k] *= f;
    }
  } else {
    throw sim::UserError("effect '" + e.name + "': no transform law");
  }
  // A curve's displacement must not go back (the features assume it); the transforms above keep it.
  return out;
}

}  // namespace calibration
