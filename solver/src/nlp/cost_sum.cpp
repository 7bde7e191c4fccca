#include "momentum/nlp/cost_sum.hpp"

namespace momentum {

void CostSum::setTerms(CostTerms terms, double dt, double terminal_weight, double jerk_weight) {
  terms_ = std::move(terms);
  jerk_ = JointJerkCost(layout_, jerk_weight, dt);
  dt_ = dt;
  terminal_weight_ = terminal_weight;
}

CostSum::Data CostSum::createData() const {
  Data data;
  for (const auto& term : terms_) data.terms.push_back(term->createData());
  return data;
}

double CostSum::value(const double* x, const KnotEvaluator& eval, Data& data) const {
  double total = 0.0;
  for (int k = 0; k < layout_.knots(); ++k) {
    const KnotPoint point{x + layout_.knot(k), eval.knot(k), k};
    for (size_t t = 0; t < terms_.size(); ++t) {
      CostData& d = data.terms[t];
      terms_[t]->calc(d, point);
      total += knotWeight(*terms_[t], k) * terms_[t]->weight().dot(d.residual.cwiseAbs2());
    }
  }
  return total + jerk_.value(x);
}

void CostSum::gradient(const double* x, const KnotEvaluator& eval, Data& data, double* grad) const {
  std::fill(grad, grad + layout_.size(), 0.0);
  for (int k = 0; k < layout_.knots(); ++k) {
    const KnotPoint point{x + layout_.knot(k), eval.knot(k), k};
    double* gk = grad + layout_.knot(k);
    for (size_t t = 0; t < terms_.size(); ++t) {
      const CostTerm& term = *terms_[t];
      CostData& d = data.terms[t];
      term.calc(d, point);
      term.calcDiff(d, point);
      const VectorX& w = term.weight();
      for (size_t a = 0; a < term.variables().size(); ++a) {
        double v = 0.0;
        for (int i = 0; i < d.residual.size(); ++i) v += w[i] * d.residual[i] * d.jacobian(i, static_cast<int>(a));
        gk[term.variables()[a]] += 2.0 * knotWeight(term, k) * v;
      }
    }
  }
  jerk_.addGradient(x, grad);
}

void CostSum::addGaussNewton(const double* x, const KnotEvaluator& eval, int k, double scale, bool include_kinematic,
                             Data& data, EntrySink add) const {
  const KnotPoint point{x + layout_.knot(k), eval.knot(k), k};
  for (size_t t = 0; t < terms_.size(); ++t) {
    const CostTerm& term = *terms_[t];
    if (!include_kinematic && term.kinematic()) continue;
    CostData& d = data.terms[t];
    term.calc(d, point);
    term.calcDiff(d, point);
    const double knot_scale = scale * knotWeight(term, k);
    const VectorX& w = term.weight();
    const std::vector<int>& index = term.variables();
    const int n = static_cast<int>(index.size());
    for (int a = 0; a < n; ++a) {
      for (int b = term.diagonal() ? a : 0; b <= a; ++b) {
        double v = 0.0;
        for (int i = 0; i < d.residual.size(); ++i) v += w[i] * d.jacobian(i, a) * d.jacobian(i, b);
        const int ia = index[static_cast<size_t>(a)], ib = index[static_cast<size_t>(b)];
        add(std::max(ia, ib), std::min(ia, ib), 2.0 * knot_scale * v);
      }
    }
  }
}

void CostSum::addKinematicGradient(const double* x, const KnotKinematics& kk, int k, double scale, Data& data,
                                   double* grad_q) const {
  const KnotPoint point{x + layout_.knot(k), kk, k};
  for (size_t t = 0; t < terms_.size(); ++t) {
    const CostTerm& term = *terms_[t];
    if (!term.kinematic()) continue;
    CostData& d = data.terms[t];
    term.calc(d, point);
    term.calcDiff(d, point);
    const double knot_scale = scale * knotWeight(term, k);
    const VectorX& w = term.weight();
    for (size_t a = 0; a < term.variables().size(); ++a) {
      double v = 0.0;
      for (int i = 0; i < d.residual.size(); ++i) v += w[i] * d.residual[i] * d.jacobian(i, static_cast<int>(a));
      grad_q[a] += 2.0 * knot_scale * v;
    }
  }
}

}  // namespace momentum
