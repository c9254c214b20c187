#include "sim/material.hpp"

#include <cmath>
#include <string>

namespace sim {

PairProps mix(const Material& a, const Material& b, const PairCoefficients& c) {
  PairProps p;
  p.e_star = 1.0 / ((1 - a.poisson * a.poisson) / a.youngs + (1 - b.poisson * b.poisson) / b.youngs);
  p.g_star = 1.0 / (2 * (2 - a.poisson) * (1 + a.poisson) / a.youngs +
                    2 * (2 - b.poisson) * (1 + b.poisson) / b.youngs);
  const double le = std::log(c.restitution);
  p.beta = c.restitution >= 1.0 ? 0.0 : le / std::sqrt(le * le + kPi * kPi);
  p.mu_s = c.static_friction;
  p.mu_r = c.rolling_friction;
  p.rolling = c.rolling_model;
  return p;
}

int MaterialTable::add(const Material& m) {
  if (find(m.name) >= 0) throw UserError("material '" + m.name + "' defined twice");
  materials_.push_back(m);
  const int n = size();
  std::vector<PairCoefficients> c(n * n);
  std::vector<char> s(n * n, 0);
  for (int i = 0; i < n - 1; ++i)
    for (int j = 0; j < n - 1; ++j) {
      c[i * n + j] = coeffs_[i * (n - 1) + j];
      s[i * n + j] = coeff_set_[i * (n - 1) + j];
    }
  coeffs_ = std::move(c);
  coeff_set_ = std::move(s);
  return n - 1;
}

int MaterialTable::find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (materials_[i].name == name) return i;
  return -1;
}

void MaterialTable::set_pair(int a, int b, const PairCoefficients& c) {
  coeffs_[a * size() + b] = c;
  coeffs_[b * size() + a] = c;
  coeff_set_[a * size() + b] = coeff_set_[b * size() + a] = 1;
}

void MaterialTable::require_pair(int a, int b) const {
  if (a < 0 || b < 0 || a >= size() || b >= size())
    throw UserError("material index " + std::to_string(a < 0 || a >= size() ? a : b) + " is not defined (" +
                    std::to_string(size()) + " materials)");
  if (!has_pair(a, b))
    throw UserError("materials '" + materials_[a].name + "' and '" + materials_[b].name +
                    "' can touch in this run but their pair has no contact coefficients (restitution, friction)");
}

void MaterialTable::finalize() {
  const int n = size();
  props_.assign(n * n, PairProps{});
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      if (!coeff_set_[a * n + b]) continue;  // pair never in contact in this run
      props_[a * n + b] = mix(materials_[a], materials_[b], coeffs_[a * n + b]);
    }
}

bool MaterialTable::any_rolling_spring() const {
  for (const auto& p : props_)
    if (p.rolling == RollingModel::elastic_plastic) return true;
  return false;
}

}  // namespace sim
